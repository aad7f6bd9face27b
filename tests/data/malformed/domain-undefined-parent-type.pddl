; expect: 4:11: undefined parent type vehicle
(define (domain types)
  (:requirements :typing)
  (:types truck car - vehicle
          block)
  (:predicates (clear ?x - block)))
