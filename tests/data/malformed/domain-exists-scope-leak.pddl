; expect: 8:41: unbound variable ?y
(define (domain scope)
  (:requirements :existential-preconditions)
  (:predicates (on ?x ?y) (clear ?x))
  (:action sweep
    :parameters (?x)
    :precondition (exists (?y) (on ?x ?y))
    :effect (and (clear ?x) (not (on ?x ?y)))))
