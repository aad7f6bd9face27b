; A hall (room2) with three rooms off it: room1 (door1), room3 (door2), room4 (door3).
(define (problem house2)
  (:domain lights)
  (:instruction "Switch off every lamp in the house.")
  (:objects room1 room2 room3 room4 - room
            door1 door2 door3 - door
            lamp1 lamp2 lamp3 - lamp)
  (:init (robot-in room2)
         (door-joins door1 room1 room2) (door-joins door1 room2 room1)
         (door-joins door2 room2 room3) (door-joins door2 room3 room2)
         (door-joins door3 room2 room4) (door-joins door3 room4 room2)
         (door-open door1)
         (lamp-in lamp1 room1) (lamp-in lamp2 room3) (lamp-in lamp3 room4)
         (lamp-on lamp2) (lamp-on lamp3)
         (has-window room4))
  (:goal (and (not (lamp-on lamp1)) (not (lamp-on lamp2)) (not (lamp-on lamp3)))))
