; expect: 6:36: undefined predicate clera in skill stack (did you mean 'clear'?)
(define (domain undef)
  (:predicates (on ?x ?y) (clear ?x))
  (:action stack
    :parameters (?x ?y)
    :precondition (and (clear ?x) (clera ?y))
    :effect (on ?x ?y)))
