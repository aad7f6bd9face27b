; expect: TODO
(define (domain text)
  (:predicates (holding ?x))
  (:action pick
    :parameters (?x)
    :effect (holding ?x)
    :text "pick {?z}"))
