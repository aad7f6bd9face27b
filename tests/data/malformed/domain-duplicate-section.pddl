; expect: 5:3: duplicate (:predicates ...) section
(define (domain dups)
  (:predicates (clear ?x))
  (:action noop :parameters (?x) :effect (clear ?x))
  (:predicates (on ?x ?y)))
