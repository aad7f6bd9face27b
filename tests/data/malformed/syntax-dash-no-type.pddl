; expect: TODO
(define (domain dashes)
  (:requirements :typing)
  (:types block)
  (:predicates (clear ?x -)))
