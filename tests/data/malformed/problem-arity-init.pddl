; expect: TODO
(define (problem p1)
  (:domain corpus)
  (:objects a b)
  (:init (clear a)
         (on a)
         (handempty))
  (:goal (holding a)))
