; expect: 6:14: unbound variable ?x in goal
(define (problem p1)
  (:domain corpus)
  (:objects a b)
  (:init (clear a) (on a b) (handempty))
  (:goal (on ?x a)))
