; expect: TODO
(define (domain types)
  (:requirements :typing)
  (:types truck car - vehicle
          block)
  (:predicates (clear ?x - block)))
