; Two rooms joined by two doors (door1 and door2); the robot starts in roomb, door2 is open.
(define (problem house3)
  (:domain lights)
  (:instruction "Close door2 and turn on lamp1.")
  (:objects rooma roomb - room
            door1 door2 - door
            lamp1 lamp2 - lamp)
  (:init (robot-in roomb)
         (door-joins door1 rooma roomb) (door-joins door1 roomb rooma)
         (door-joins door2 rooma roomb) (door-joins door2 roomb rooma)
         (door-open door2)
         (lamp-in lamp1 rooma) (lamp-in lamp2 roomb)
         (lamp-on lamp2)
         (has-window rooma))
  (:goal (and (not (door-open door2)) (lamp-on lamp1))))
