; expect: 3:78: unbound variable ?q
(define (domain crlf)
  (:predicates (on ?x ?y)) (:action stack :parameters (?x ?y) :effect (on ?x ?q)))
