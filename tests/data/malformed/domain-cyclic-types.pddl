; expect: 4:11: type block inherits from itself: block -> surface -> thing -> block
(define (domain cycle)
  (:requirements :typing)
  (:types block - surface
          surface - thing
          thing - block)
  (:predicates (clear ?x - block)))
