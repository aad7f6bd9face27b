; expect: 7:5: names {?z}, which is not a parameter
(define (domain text)
  (:predicates (holding ?x))
  (:action pick
    :parameters (?x)
    :effect (holding ?x)
    :text "pick {?z}"))
