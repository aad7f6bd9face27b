; expect: 4:11: type block inherits from itself
(define (domain cycle)
  (:requirements :typing)
  (:types block - block)
  (:predicates (clear ?x - block)))
