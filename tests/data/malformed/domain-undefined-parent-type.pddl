; expect: 4:23: undefined parent type vehicle
(define (domain types)
  (:requirements :typing)
  (:types truck car - vehicle
          block)
  (:predicates (clear ?x - block)))
