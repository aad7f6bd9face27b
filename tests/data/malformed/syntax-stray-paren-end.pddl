; expect: 7:1: unexpected ')' after the end of the (define ...) form
(define (domain stray)
  (:predicates (clear ?x))
  (:action noop
    :parameters (?x)
    :effect (clear ?x)))
)
