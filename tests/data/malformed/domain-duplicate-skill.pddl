; expect: 5:12: duplicate skill noop
(define (domain dups)
  (:predicates (clear ?x))
  (:action noop :parameters (?x) :effect (clear ?x))
  (:action NOOP :parameters (?x) :effect (clear ?x)))
