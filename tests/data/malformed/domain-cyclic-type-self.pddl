; expect: TODO
(define (domain cycle)
  (:requirements :typing)
  (:types block - block)
  (:predicates (clear ?x - block)))
