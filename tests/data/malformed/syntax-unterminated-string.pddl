; expect: 7:11: unterminated string
(define (domain strings)
  (:predicates (clear ?x))
  (:action noop
    :parameters (?x)
    :effect (clear ?x)
    :text "do nothing with {?x}))
