; expect: TODO
(define (domain dups)
  (:predicates (clear ?x))
  (:action noop :parameters (?x) :effect (clear ?x))
  (:predicates (on ?x ?y)))
