; expect: TODO
(define (domain cycle)
  (:requirements :typing)
  (:types block - surface
          surface - thing
          thing - block)
  (:predicates (clear ?x - block)))
