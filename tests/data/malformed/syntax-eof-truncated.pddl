; expect: 7:21: unexpected end of file (3 unclosed '(')
(define (domain truncated)
  (:predicates (clear ?x) (holding ?x))
  (:action pick
    :parameters (?x)
    :precondition (and (clear ?x))
    :effect (holding
