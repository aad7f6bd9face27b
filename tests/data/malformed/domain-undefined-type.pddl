; expect: 7:23: undefined type blok in skill noop (did you mean 'block'?)
(define (domain types)
  (:requirements :typing)
  (:types block)
  (:predicates (clear ?x - block))
  (:action noop
    :parameters (?x - blok)
    :effect (clear ?x)))
