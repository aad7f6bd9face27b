; expect: TODO
(define (domain consts)
  (:constants floor)
  (:predicates (on ?x ?y) (clear ?x))
  (:action put-down
    :parameters (?x)
    :precondition (clear ?x)
    :effect (on ?x table)))
