; expect: TODO
(define (problem p1)
  (:domain corpus)
  (:objects a b)
  (:init (clear a) (on ?x b) (handempty))
  (:goal (holding a)))
