; expect: TODO
(define (domain empty)
  (:predicates (clear ?x))
  (:action)
  (:action noop :parameters (?x) :effect (clear ?x)))
