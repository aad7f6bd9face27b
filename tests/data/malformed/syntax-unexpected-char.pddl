; expect: 6:26: unexpected character '['
(define (domain chars)
  (:predicates (on ?x ?y))
  (:action stack
    :parameters (?x ?y)
    :precondition (on ?x [?y])
    :effect (on ?x ?y)))
