; expect: 5:24: duplicate parameter ?x
(define (domain dups)
  (:predicates (on ?x ?y))
  (:action stack
    :parameters (?x ?y ?x)
    :effect (on ?x ?y)))
