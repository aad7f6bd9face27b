; expect: 5:21: undefined predicate ontable in :init
(define (problem p1)
  (:domain corpus)
  (:objects a b)
  (:init (clear a) (ontable b) (handempty))
  (:goal (holding a)))
