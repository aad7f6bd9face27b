; expect: 4:12: unexpected '?noop'; expected a name
(define (domain names)
  (:predicates (clear ?x))
  (:action ?noop
    :parameters (?x)
    :effect (clear ?x)))
