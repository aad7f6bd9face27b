; expect: 2:17: unexpected '2blocks'; expected a name
(define (domain 2blocks)
  (:predicates (clear ?x)))
