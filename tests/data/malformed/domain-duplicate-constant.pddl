; expect: 3:27: duplicate constant table
(define (domain dups)
  (:constants table floor table)
  (:predicates (clear ?x)))
