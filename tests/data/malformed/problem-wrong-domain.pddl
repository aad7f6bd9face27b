; expect: 3:12: is for domain blocksworld, not corpus
(define (problem p1)
  (:domain blocksworld)
  (:objects a b)
  (:init (clear a) (on a b) (handempty))
  (:goal (holding a)))
