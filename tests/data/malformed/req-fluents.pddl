; expect: TODO
(define (domain fluents)
  (:requirements :strips :fluents)
  (:functions (fuel ?x))
  (:predicates (clear ?x)))
