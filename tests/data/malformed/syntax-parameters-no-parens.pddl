; expect: 5:17: unexpected '?x'; expected '('
(define (domain params)
  (:predicates (on ?x ?y))
  (:action stack
    :parameters ?x ?y
    :precondition (on ?x ?y)
    :effect (on ?y ?x)))
