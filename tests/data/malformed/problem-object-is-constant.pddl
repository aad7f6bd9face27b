; expect: 4:17: object table is already a constant
(define (problem p1)
  (:domain corpus)
  (:objects a b table)
  (:init (clear a) (on a b) (handempty))
  (:goal (holding a)))
