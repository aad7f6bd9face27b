; expect: TODO
(define (problem p1)
  (:domain corpus)
  (:objects a b)
  (:init (clear a) (on a b) (handempty))
  (:goal (on b c)))
