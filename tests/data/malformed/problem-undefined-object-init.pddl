; expect: 5:26: undefined object c in :init
(define (problem p1)
  (:domain corpus)
  (:objects a b)
  (:init (clear a) (on a c) (handempty))
  (:goal (holding a)))
