; expect: TODO
(define (domain eof)
  (:predicates (clear ?x))
  (:action noop
    :parameters (?x)
    :precondition (clear ?x)
    :effect (clear ?x))
