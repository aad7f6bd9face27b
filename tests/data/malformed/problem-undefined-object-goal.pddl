; expect: 6:16: undefined object or constant c in goal
(define (problem p1)
  (:domain corpus)
  (:objects a b)
  (:init (clear a) (on a b) (handempty))
  (:goal (on b c)))
