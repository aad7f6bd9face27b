; expect: 6:3: duplicate (:init ...) section
(define (problem p1)
  (:domain corpus)
  (:objects a b)
  (:init (clear a) (on a b))
  (:init (handempty))
  (:goal (holding a)))
