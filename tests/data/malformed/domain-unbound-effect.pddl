; expect: 7:41: unbound variable ?w
(define (domain unbound)
  (:predicates (on ?x ?y) (clear ?x))
  (:action stack
    :parameters (?x ?y)
    :precondition (clear ?x)
    :effect (and (on ?x ?y) (not (clear ?w)))))
