; expect: 5:17: duplicate predicate clear
(define (domain dups)
  (:predicates (clear ?x)
               (on ?x ?y)
               (clear ?y)))
