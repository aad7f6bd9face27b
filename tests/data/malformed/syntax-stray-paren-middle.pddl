; expect: 4:3: an extra ')' before it may have closed the definition early
(define (domain stray)
  (:predicates (clear ?x)))
  (:action noop
    :parameters (?x)
    :effect (clear ?x)))
