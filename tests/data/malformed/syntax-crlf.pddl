; expect: 3:36: unexpected character '}'
(define (domain crlf)
  (:predicates (on ?x ?y) (clear ?x})
  (:action stack :parameters (?x ?y) :effect (on ?x ?y)))
