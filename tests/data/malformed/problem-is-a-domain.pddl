; expect: TODO
(define (domain corpus)
  (:predicates (clear ?x)))
