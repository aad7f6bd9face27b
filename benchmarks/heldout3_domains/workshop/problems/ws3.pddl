; Three benches. Robot at bench3, hand free. drill1 at bench2; sander1 at bench1,
; sander2 at bench3. part1 and part2 at bench1, part3 and part4 at bench2.
; part1 is drilled and sanded, part3 is sanded.
(define (problem ws3)
  (:domain workshop)
  (:instruction "Put part4 on bench3.")
  (:objects bench1 bench2 bench3 - bench
            drill1 - drill
            sander1 sander2 - sander
            part1 part2 part3 part4 - part)
  (:init (at-bot bench3) (handfree)
         (on drill1 bench2) (on sander1 bench1) (on sander2 bench3)
         (on part1 bench1) (on part2 bench1) (on part3 bench2) (on part4 bench2)
         (drilled part1) (sanded part1) (sanded part3))
  (:goal (on part4 bench3)))
