; expect: TODO
(define (domain truncated)
  (:predicates (clear ?x) (holding ?x))
  (:action pick
    :parameters (?x)
    :precondition (and (clear ?x))
    :effect (holding
