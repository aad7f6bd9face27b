; expect: TODO
(define (domain arity)
  (:predicates (on ?x ?y) (clear ?x))
  (:action stack
    :parameters (?x ?y)
    :precondition (clear ?x)
    :effect (and (on ?x ?y) (not (clear ?x ?y)))))
