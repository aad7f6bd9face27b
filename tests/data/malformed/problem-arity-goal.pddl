; expect: 6:27: predicate clear takes 1 argument, got 2 in goal
(define (problem p1)
  (:domain corpus)
  (:objects a b)
  (:init (clear a) (on a b) (handempty))
  (:goal (and (holding a) (clear a b))))
