; expect: 6:35: unexpected '('; expected ')'
(define (domain nots)
  (:predicates (clear ?x) (holding ?x))
  (:action pick
    :parameters (?x)
    :precondition (not (clear ?x) (holding ?x))
    :effect (holding ?x)))
