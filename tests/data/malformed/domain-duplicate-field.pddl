; expect: 7:5: duplicate :effect in skill noop
(define (domain dups)
  (:predicates (clear ?x) (on ?x ?y))
  (:action noop
    :parameters (?x)
    :effect (clear ?x)
    :effect (on ?x ?x)))
