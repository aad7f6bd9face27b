; expect: 6:25: unexpected ')'
(define (domain empty)
  (:predicates (clear ?x) (holding ?x))
  (:action pick
    :parameters (?x)
    :precondition (and () (clear ?x))
    :effect (holding ?x)))
