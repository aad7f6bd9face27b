; expect: 7:18: undefined type blok
(define (domain types)
  (:requirements :typing)
  (:types block)
  (:predicates (clear ?x - block))
  (:action noop
    :parameters (?x - blok)
    :effect (clear ?x)))
