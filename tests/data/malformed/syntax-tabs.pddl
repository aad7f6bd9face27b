; expect: TODO
(define (domain tabs)
	(:predicates	(on ?x ?y)	(clear ?x))
	(:action stack
		:parameters	?x ?y
		:effect (on ?x ?y)))
