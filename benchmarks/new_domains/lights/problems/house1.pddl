; Three rooms in a row: rooma - door1 - roomb - door2 - roomc. Both doors closed.
(define (problem house1)
  (:domain lights)
  (:instruction "Turn on the lamp in roomc.")
  (:objects rooma roomb roomc - room
            door1 door2 - door
            lamp1 lamp2 lamp3 - lamp)
  (:init (robot-in rooma)
         (door-joins door1 rooma roomb) (door-joins door1 roomb rooma)
         (door-joins door2 roomb roomc) (door-joins door2 roomc roomb)
         (lamp-in lamp1 rooma) (lamp-in lamp2 roomb) (lamp-in lamp3 roomc)
         (lamp-on lamp1)
         (has-window roomb))
  (:goal (lamp-on lamp3)))
