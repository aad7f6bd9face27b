; expect: 6:42: unbound variable ?z
(define (domain unbound)
  (:predicates (on ?x ?y) (clear ?x))
  (:action stack
    :parameters (?x ?y)
    :precondition (and (clear ?x) (clear ?z))
    :effect (on ?x ?y)))
