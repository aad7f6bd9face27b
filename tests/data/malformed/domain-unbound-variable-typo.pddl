; expect: 7:20: unbound variable ?top in skill stack (did you mean '?to'?)
(define (domain unbound)
  (:predicates (on ?x ?y) (clear ?x))
  (:action stack
    :parameters (?x ?to)
    :precondition (clear ?to)
    :effect (on ?x ?top)))
