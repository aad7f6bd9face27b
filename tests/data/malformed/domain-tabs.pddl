; expect: TODO
(define (domain tabs)
	(:predicates (on ?x ?y) (clear ?x))
	(:action stack
		:parameters (?x ?y)
		:precondition (and	(clear ?x)	(clear ?y ?x))
		:effect (on ?x ?y)))
