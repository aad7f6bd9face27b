; expect: 9:16: object b1 has type block, but argument ?r of free needs robot
; domain: _typed_domain.pddl
(define (problem p1)
  (:domain typed-corpus)
  (:objects b1 b2 - block r1 - robot)
  (:init (free r1)
         (on b1 b2)
         (on b2 table)
         (free b1))
  (:goal (holding r1 b1)))
