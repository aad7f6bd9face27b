; expect: TODO
(define (domain costs)
  (:requirements :strips :action-costs)
  (:predicates (clear ?x))
  (:functions (total-cost))
  (:action noop
    :parameters (?x)
    :effect (and (clear ?x) (increase (total-cost) 1))))
