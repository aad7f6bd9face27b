; expect: 2:1: expected a problem, found a domain
(define (domain corpus)
  (:predicates (clear ?x)))
