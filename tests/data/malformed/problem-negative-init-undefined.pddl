; expect: 5:16: undefined predicate ghost in :init
(define (problem p1)
  (:domain corpus)
  (:objects a b)
  (:init (not (ghost a)) (clear a))
  (:goal (holding a)))
