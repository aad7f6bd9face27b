; expect: TODO
(define (domain dups)
  (:constants table floor table)
  (:predicates (clear ?x)))
