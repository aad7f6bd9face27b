; expect: 6:36: undefined predicate holding
(define (domain undef)
  (:predicates (on ?x ?y) (clear ?x))
  (:action stack
    :parameters (?x ?y)
    :precondition (and (clear ?x) (holding ?x))
    :effect (on ?x ?y)))
