; expect: TODO
(define (domain crlf)
  (:predicates (on ?x ?y)) (:action stack :parameters (?x ?y) :effect (on ?x ?q)))
