; Three benches. drill1 and the robot at bench1, sander1 at bench3;
; part1 at bench2, part2 at bench3. Nothing drilled or sanded yet.
(define (problem ws1)
  (:domain workshop)
  (:instruction "Drill part1.")
  (:objects bench1 bench2 bench3 - bench
            drill1 - drill
            sander1 - sander
            part1 part2 - part)
  (:init (at-bot bench1) (handfree)
         (on drill1 bench1) (on sander1 bench3)
         (on part1 bench2) (on part2 bench3))
  (:goal (drilled part1)))
