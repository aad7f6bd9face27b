; expect: TODO
(define (domain 2blocks)
  (:predicates (clear ?x)))
