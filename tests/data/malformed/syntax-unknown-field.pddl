; expect: 6:5: unexpected ':effects' (did you mean ':effect'?)
(define (domain fields)
  (:predicates (clear ?x))
  (:action noop
    :parameters (?x)
    :effects (clear ?x)))
