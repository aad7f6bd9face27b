; expect: TODO
(define (domain dashes)
  (:requirements :typing)
  (:types block - object - object)
  (:predicates (clear ?x - block)))
