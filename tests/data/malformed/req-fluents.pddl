; expect: 3:26: unsupported requirement :fluents
(define (domain fluents)
  (:requirements :strips :fluents)
  (:functions (fuel ?x))
  (:predicates (clear ?x)))
