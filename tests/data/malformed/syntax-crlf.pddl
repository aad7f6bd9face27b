; expect: TODO
(define (domain crlf)
  (:predicates (on ?x ?y) (clear ?x})
  (:action stack :parameters (?x ?y) :effect (on ?x ?y)))
