; expect: 8:20: undefined constant table
(define (domain consts)
  (:constants floor)
  (:predicates (on ?x ?y) (clear ?x))
  (:action put-down
    :parameters (?x)
    :precondition (clear ?x)
    :effect (on ?x table)))
