; Two stations at either end of three blocks: station-1 - block-1 - block-2 - block-3 - station-2.
; engine-1 is full and at station-2 with firefighter-2 on board; engine-2 is empty at block-1,
; where firefighter-1 is standing. Hydrants at station-1 and block-1. block-2 and block-3 are
; burning, civilian-1 is trapped on block-2 and civilian-2 on block-3.
(define (problem fire3)
  (:domain fire-brigade)
  (:instruction "Drive engine-2 to station-1.")
  (:objects engine-1 engine-2 - engine
            firefighter-1 firefighter-2 - firefighter
            station-1 station-2 block-1 block-2 block-3 - location
            civilian-1 civilian-2 - civilian)
  (:init (engine-at engine-1 station-2) (water-full engine-1) (on-board firefighter-2 engine-1)
         (engine-at engine-2 block-1) (firefighter-at firefighter-1 block-1)
         (connected station-1 block-1) (connected block-1 station-1)
         (connected block-1 block-2) (connected block-2 block-1)
         (connected block-2 block-3) (connected block-3 block-2)
         (connected block-3 station-2) (connected station-2 block-3)
         (hydrant-at station-1) (hydrant-at block-1)
         (on-fire block-2) (on-fire block-3)
         (trapped civilian-1 block-2) (trapped civilian-2 block-3))
  (:goal (engine-at engine-2 station-1)))
