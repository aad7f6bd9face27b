; expect: 5:32: undefined type robt in object r1 (did you mean 'robot' or 'object'?)
; domain: _typed_domain.pddl
(define (problem p1)
  (:domain typed-corpus)
  (:objects b1 b2 - block r1 - robt)
  (:init (on b1 b2))
  (:goal (on b2 b1)))
