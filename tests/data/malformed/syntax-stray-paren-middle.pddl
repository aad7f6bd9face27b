; expect: TODO
(define (domain stray)
  (:predicates (clear ?x)))
  (:action noop
    :parameters (?x)
    :effect (clear ?x)))
