; expect: TODO
(define (domain fields)
  (:predicates (clear ?x))
  (:action noop
    :parameters (?x)
    :effects (clear ?x)))
