; Library robot: walks between rooms, takes books off shelves, stamps them at a
; room with a circulation desk, and puts them back on shelves.
(define (domain library)
  (:requirements :strips :typing :negative-preconditions)
  (:types room shelf book)
  (:predicates
    (at-robot ?r - room)
    (connected ?r1 - room ?r2 - room)
    (shelfin ?s - shelf ?r - room)
    (onshelf ?b - book ?s - shelf)
    (holding ?b - book)
    (handempty)
    (stamped ?b - book)
    (hasdesk ?r - room)
    (rare ?b - book))

  (:skill move
    :parameters (?from - room ?to - room)
    :precondition (and (at-robot ?from) (connected ?from ?to))
    :effect (and (at-robot ?to) (not (at-robot ?from))))

  (:skill pickup
    :parameters (?b - book ?s - shelf ?r - room)
    :precondition (and (at-robot ?r) (shelfin ?s ?r) (onshelf ?b ?s) (handempty))
    :effect (and (holding ?b) (not (onshelf ?b ?s)) (not (handempty))))

  (:skill putdown
    :parameters (?b - book ?s - shelf ?r - room)
    :precondition (and (at-robot ?r) (shelfin ?s ?r) (holding ?b))
    :effect (and (onshelf ?b ?s) (handempty) (not (holding ?b))))

  (:skill stamp
    :parameters (?b - book ?r - room)
    :precondition (and (at-robot ?r) (hasdesk ?r) (holding ?b) (not (stamped ?b)))
    :effect (stamped ?b)))
