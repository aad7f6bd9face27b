; expect: 6:35: predicate on takes 2 arguments, got 1
(define (domain arity)
  (:predicates (on ?x ?y) (clear ?x))
  (:action stack
    :parameters (?x ?y)
    :precondition (and (clear ?x) (on ?x))
    :effect (on ?x ?y)))
