; expect: 6:33: predicate clear takes 1 argument, got 2
(define (domain tabs)
	(:predicates (on ?x ?y) (clear ?x))
	(:action stack
		:parameters (?x ?y)
		:precondition (and	(clear ?x)	(clear ?y ?x))
		:effect (on ?x ?y)))
