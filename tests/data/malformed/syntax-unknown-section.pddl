; expect: 3:4: unexpected ':predicate'
(define (domain sections)
  (:predicate (clear ?x)))
