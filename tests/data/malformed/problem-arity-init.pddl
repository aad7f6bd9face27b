; expect: 6:10: predicate on takes 2 arguments, got 1 in :init
(define (problem p1)
  (:domain corpus)
  (:objects a b)
  (:init (clear a)
         (on a)
         (handempty))
  (:goal (holding a)))
