; expect: TODO
(define (domain names)
  (:predicates (clear ?x)
               (?on ?x ?y)))
