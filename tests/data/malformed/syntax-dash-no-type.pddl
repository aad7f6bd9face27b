; expect: 5:27: unexpected ')'; expected '(', a name
(define (domain dashes)
  (:requirements :typing)
  (:types block)
  (:predicates (clear ?x -)))
