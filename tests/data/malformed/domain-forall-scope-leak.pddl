; expect: 8:31: unbound variable ?y
(define (domain scope)
  (:requirements :universal-preconditions)
  (:predicates (on ?x ?y) (clear ?x))
  (:action sweep
    :parameters (?x)
    :precondition (and (forall (?y) (on ?y ?x))
                       (clear ?y))
    :effect (clear ?x)))
