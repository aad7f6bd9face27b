; engine-1 ran dry and is at street-2 with firefighter-1 on board; engine-2 and engine-3 are
; full and at station-1 with firefighter-2; firefighter-3 is on foot at street-1, where the only
; hydrant is. street-3 is on fire with civilian-1 trapped there; civilian-2 is trapped at
; street-1. Roads form a line: station-1 - street-1 - street-2 - street-3.
(define (problem fire2)
  (:domain fire-brigade)
  (:instruction "Refill engine-1 with water.")
  (:objects engine-1 engine-2 engine-3 - engine
            firefighter-1 firefighter-2 firefighter-3 - firefighter
            station-1 street-1 street-2 street-3 - location
            civilian-1 civilian-2 - civilian)
  (:init (engine-at engine-1 street-2) (on-board firefighter-1 engine-1)
         (engine-at engine-2 station-1) (water-full engine-2)
         (engine-at engine-3 station-1) (water-full engine-3)
         (firefighter-at firefighter-2 station-1) (firefighter-at firefighter-3 street-1)
         (connected station-1 street-1) (connected street-1 station-1)
         (connected street-1 street-2) (connected street-2 street-1)
         (connected street-2 street-3) (connected street-3 street-2)
         (hydrant-at street-1)
         (on-fire street-3)
         (trapped civilian-1 street-3) (trapped civilian-2 street-1))
  (:goal (water-full engine-1)))
