; expect: TODO
(define (domain dups)
  (:predicates (clear ?x)
               (on ?x ?y)
               (clear ?y)))
