; expect: TODO
(define (domain either)
  (:requirements :typing)
  (:types block ball)
  (:predicates (clear ?x - (either block ball))))
