; expect: 6:30: undefined type robot
(define (domain types)
  (:requirements :typing)
  (:types block)
  (:predicates (clear ?x - block)
               (holding ?r - robot ?x - block)))
