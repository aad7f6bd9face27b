; expect: 3:27: names {?top}, which is not a parameter
(define (domain text)
  (:predicates (on ?x ?y) :text "{?x} is on {?top}"))
