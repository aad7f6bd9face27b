; expect: 2:10: unexpected 'domainfoo' (did you mean 'domain'?)
(define (domainfoo)
  (:predicates (p)))
