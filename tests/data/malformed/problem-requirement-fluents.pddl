; expect: 4:18: unsupported requirement :numeric-fluents
(define (problem p1)
  (:domain corpus)
  (:requirements :numeric-fluents)
  (:objects a b)
  (:init (clear a) (on a b) (handempty) (= (weight a) 3))
  (:goal (holding a)))
