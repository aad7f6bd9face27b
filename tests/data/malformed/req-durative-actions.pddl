; expect: 4:18: unsupported requirement :durative-actions
(define (domain durative)
  (:requirements :typing
                 :durative-actions)
  (:predicates (clear ?x))
  (:durative-action noop
    :parameters (?x)
    :duration (= ?duration 1)
    :condition (at start (clear ?x))
    :effect (at end (clear ?x))))
