; expect: 7:38: r1 has type robot, but argument ?s of on needs surface
; domain: _typed_domain.pddl
(define (problem p1)
  (:domain typed-corpus)
  (:objects b1 b2 - block r1 - robot)
  (:init (free r1) (on b1 b2) (on b2 table))
  (:goal (and (holding r1 b1) (on b2 r1))))
