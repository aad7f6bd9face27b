; expect: 7:35: undefined predicate holding
(define (domain undef)
  (:predicates (on ?x ?y) (clear ?x))
  (:action stack
    :parameters (?x ?y)
    :precondition (clear ?x)
    :effect (and (on ?x ?y) (not (holding ?x)))))
