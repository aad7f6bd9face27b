; Both engines and both firefighters are at station-1; only engine-1 has water. Hydrants at
; station-1 and street-3. street-2 and street-4 are burning, civilian-1 is trapped on street-2.
; Roads: station-1 - street-1, street-1 - street-2, street-1 - street-3, street-3 - street-4.
(define (problem fire1)
  (:domain fire-brigade)
  (:instruction "Put firefighter-1 on engine-1.")
  (:objects engine-1 engine-2 - engine
            firefighter-1 firefighter-2 - firefighter
            station-1 street-1 street-2 street-3 street-4 - location
            civilian-1 - civilian)
  (:init (engine-at engine-1 station-1) (engine-at engine-2 station-1) (water-full engine-1)
         (firefighter-at firefighter-1 station-1) (firefighter-at firefighter-2 station-1)
         (connected station-1 street-1) (connected street-1 station-1)
         (connected street-1 street-2) (connected street-2 street-1)
         (connected street-1 street-3) (connected street-3 street-1)
         (connected street-3 street-4) (connected street-4 street-3)
         (hydrant-at station-1) (hydrant-at street-3)
         (on-fire street-2) (on-fire street-4)
         (trapped civilian-1 street-2))
  (:goal (on-board firefighter-1 engine-1)))
