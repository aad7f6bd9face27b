; expect: 5:28: 'either' types are not supported
(define (domain either)
  (:requirements :typing)
  (:types block ball)
  (:predicates (clear ?x - (either block ball))))
