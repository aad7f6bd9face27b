; expect: 2:1: has no (:domain NAME) section
(define (problem p1)
  (:objects a b)
  (:init (clear a) (on a b) (handempty))
  (:goal (holding a)))
