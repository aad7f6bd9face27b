; expect: TODO
(define (problem p) (:domain corpus)
  (:objects a b)
  (:init (clear a))
  (:goal (on a b)))
