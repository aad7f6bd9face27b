; expect: 4:28: '- object' has no names before it
(define (domain dashes)
  (:requirements :typing)
  (:types block - object - object)
  (:predicates (clear ?x - block)))
