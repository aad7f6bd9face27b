; Household robot that walks between rooms, opens and closes doors, and switches lamps.
(define (domain lights)
  (:requirements :strips :typing :negative-preconditions)
  (:types room door lamp)
  (:predicates
    (robot-in ?r - room)
    (door-joins ?d - door ?r1 - room ?r2 - room)
    (door-open ?d - door)
    (lamp-in ?l - lamp ?r - room)
    (lamp-on ?l - lamp)
    (has-window ?r - room))

  (:action walk
    :parameters (?from - room ?to - room ?d - door)
    :precondition (and (robot-in ?from) (door-joins ?d ?from ?to) (door-open ?d))
    :effect (and (robot-in ?to) (not (robot-in ?from))))

  (:action open-door
    :parameters (?d - door ?r1 - room ?r2 - room)
    :precondition (and (robot-in ?r1) (door-joins ?d ?r1 ?r2) (not (door-open ?d)))
    :effect (door-open ?d))

  (:action close-door
    :parameters (?d - door ?r1 - room ?r2 - room)
    :precondition (and (robot-in ?r1) (door-joins ?d ?r1 ?r2) (door-open ?d))
    :effect (not (door-open ?d)))

  (:action turn-on
    :parameters (?l - lamp ?r - room)
    :precondition (and (robot-in ?r) (lamp-in ?l ?r) (not (lamp-on ?l)))
    :effect (lamp-on ?l))

  (:action turn-off
    :parameters (?l - lamp ?r - room)
    :precondition (and (robot-in ?r) (lamp-in ?l ?r) (lamp-on ?l))
    :effect (not (lamp-on ?l))))
