; expect: 7:20: '- block' has no names before it
(define (domain dashes)
  (:requirements :typing)
  (:types block)
  (:predicates (clear ?x - block))
  (:action noop
    :parameters (- block ?x)
    :effect (clear ?x)))
