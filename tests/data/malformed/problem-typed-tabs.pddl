; expect: 6:19: predicate on takes 2 arguments, got 3 in :init
; domain: _typed_domain.pddl
(define (problem p1)
	(:domain typed-corpus)
	(:objects	b1 b2 - block	r1 - robot)
	(:init	(free r1)	(on b1 b2 table))
	(:goal (holding r1 b1)))
