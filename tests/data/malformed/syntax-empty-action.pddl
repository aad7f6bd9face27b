; expect: 4:11: unexpected ')'; expected a name
(define (domain empty)
  (:predicates (clear ?x))
  (:action)
  (:action noop :parameters (?x) :effect (clear ?x)))
