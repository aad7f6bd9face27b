; expect: 5:11: duplicate type block
(define (domain dups)
  (:requirements :typing)
  (:types block robot
          block)
  (:predicates (clear ?x - block)))
