; expect: 2:1: expected a domain, found a problem
(define (problem p) (:domain corpus)
  (:objects a b)
  (:init (clear a))
  (:goal (on a b)))
