; expect: 5:13: duplicate object b
(define (problem p1)
  (:domain corpus)
  (:objects a b c
            b)
  (:init (clear a) (on a b) (handempty))
  (:goal (holding a)))
