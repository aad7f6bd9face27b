; expect: TODO
(define (domain params)
  (:predicates (on ?x ?y))
  (:action stack
    :parameters ?x ?y
    :precondition (on ?x ?y)
    :effect (on ?y ?x)))
