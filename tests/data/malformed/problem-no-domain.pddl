; expect: TODO
(define (problem p1)
  (:objects a b)
  (:init (clear a) (on a b) (handempty))
  (:goal (holding a)))
