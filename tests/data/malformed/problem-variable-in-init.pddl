; expect: 5:24: variable ?x in :init; initial facts must be ground
(define (problem p1)
  (:domain corpus)
  (:objects a b)
  (:init (clear a) (on ?x b) (handempty))
  (:goal (holding a)))
