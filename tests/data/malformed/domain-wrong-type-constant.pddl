; expect: 10:20: arm has type robot, but argument ?y of on needs block
(define (domain consts)
  (:requirements :typing)
  (:types block robot)
  (:constants arm - robot)
  (:predicates (on ?x - block ?y - block) (holding ?r - robot ?x - block))
  (:action put
    :parameters (?x - block)
    :precondition (holding arm ?x)
    :effect (on ?x arm)))
