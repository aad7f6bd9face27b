; expect: 8:25: unbound variable ?y
(define (domain scope)
  (:requirements :conditional-effects)
  (:predicates (on ?x ?y) (clear ?x))
  (:action sweep
    :parameters (?x)
    :effect (and (forall (?y) (not (on ?y ?x)))
                 (clear ?y))))
