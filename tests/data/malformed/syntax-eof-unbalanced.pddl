; expect: 7:24: unexpected end of file (1 unclosed '(')
(define (domain eof)
  (:predicates (clear ?x))
  (:action noop
    :parameters (?x)
    :precondition (clear ?x)
    :effect (clear ?x))
