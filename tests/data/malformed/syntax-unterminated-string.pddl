; expect: TODO
(define (domain strings)
  (:predicates (clear ?x))
  (:action noop
    :parameters (?x)
    :effect (clear ?x)
    :text "do nothing with {?x}))
