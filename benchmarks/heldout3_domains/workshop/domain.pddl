; Workshop robot: moves between workbenches, picks up and drops tools and parts (one item
; at a time), drills a part with a drill it is holding, and sands a part with a sander.
; The part must lie on the bench the robot is standing at.
(define (domain workshop)
  (:requirements :strips :typing :negative-preconditions)
  (:types bench item - object
          tool part - item
          drill sander - tool)
  (:predicates
    (at-bot ?b - bench)
    (on ?x - item ?b - bench)
    (holding ?x - item)
    (handfree)
    (drilled ?p - part)
    (sanded ?p - part))

  (:skill move
    :parameters (?from - bench ?to - bench)
    :precondition (at-bot ?from)
    :effect (and (at-bot ?to) (not (at-bot ?from))))

  (:skill pick
    :parameters (?x - item ?b - bench)
    :precondition (and (at-bot ?b) (on ?x ?b) (handfree))
    :effect (and (holding ?x) (not (on ?x ?b)) (not (handfree))))

  (:skill drop
    :parameters (?x - item ?b - bench)
    :precondition (and (at-bot ?b) (holding ?x))
    :effect (and (on ?x ?b) (handfree) (not (holding ?x))))

  (:skill drill
    :parameters (?p - part ?d - drill ?b - bench)
    :precondition (and (at-bot ?b) (on ?p ?b) (holding ?d) (not (drilled ?p)))
    :effect (drilled ?p))

  (:skill sand
    :parameters (?p - part ?s - sander ?b - bench)
    :precondition (and (at-bot ?b) (on ?p ?b) (holding ?s) (not (sanded ?p)))
    :effect (sanded ?p)))
