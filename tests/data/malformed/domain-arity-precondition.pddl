; expect: TODO
(define (domain arity)
  (:predicates (on ?x ?y) (clear ?x))
  (:action stack
    :parameters (?x ?y)
    :precondition (and (clear ?x) (on ?x))
    :effect (on ?x ?y)))
