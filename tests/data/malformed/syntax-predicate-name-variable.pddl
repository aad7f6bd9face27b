; expect: 4:17: unexpected '?on'; expected a name
(define (domain names)
  (:predicates (clear ?x)
               (?on ?x ?y)))
