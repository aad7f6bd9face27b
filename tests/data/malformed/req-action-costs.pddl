; expect: 3:26: unsupported requirement :action-costs
(define (domain costs)
  (:requirements :strips :action-costs)
  (:predicates (clear ?x))
  (:functions (total-cost))
  (:action noop
    :parameters (?x)
    :effect (and (clear ?x) (increase (total-cost) 1))))
