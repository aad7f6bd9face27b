; expect: 7:34: predicate clear takes 1 argument, got 2
(define (domain arity)
  (:predicates (on ?x ?y) (clear ?x))
  (:action stack
    :parameters (?x ?y)
    :precondition (clear ?x)
    :effect (and (on ?x ?y) (not (clear ?x ?y)))))
