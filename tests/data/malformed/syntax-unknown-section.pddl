; expect: TODO
(define (domain sections)
  (:predicate (clear ?x)))
