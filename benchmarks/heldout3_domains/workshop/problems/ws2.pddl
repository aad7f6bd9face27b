; Four benches. Robot at bench2 holding drill2; drill1 at bench1, sander1 at bench4.
; part1 at bench1, part2 at bench3, part3 at bench4; part2 is already drilled.
(define (problem ws2)
  (:domain workshop)
  (:instruction "Sand part3.")
  (:objects bench1 bench2 bench3 bench4 - bench
            drill1 drill2 - drill
            sander1 - sander
            part1 part2 part3 - part)
  (:init (at-bot bench2) (holding drill2)
         (on drill1 bench1) (on sander1 bench4)
         (on part1 bench1) (on part2 bench3) (on part3 bench4)
         (drilled part2))
  (:goal (sanded part3)))
