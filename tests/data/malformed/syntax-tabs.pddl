; expect: 5:15: unexpected '?x'; expected '('
(define (domain tabs)
	(:predicates	(on ?x ?y)	(clear ?x))
	(:action stack
		:parameters	?x ?y
		:effect (on ?x ?y)))
