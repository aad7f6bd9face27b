; expect: TODO
(define (domain dups)
  (:requirements :typing)
  (:types block robot
          block)
  (:predicates (clear ?x - block)))
