; expect: TODO
(define (domain dups)
  (:predicates (clear ?x))
  (:action noop :parameters (?x) :effect (clear ?x))
  (:action NOOP :parameters (?x) :effect (clear ?x)))
