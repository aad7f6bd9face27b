; expect: TODO
(define (domain text)
  (:predicates (on ?x ?y) :text "{?x} is on {?top}"))
