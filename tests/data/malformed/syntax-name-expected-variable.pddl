; expect: TODO
(define (domain names)
  (:predicates (clear ?x))
  (:action ?noop
    :parameters (?x)
    :effect (clear ?x)))
