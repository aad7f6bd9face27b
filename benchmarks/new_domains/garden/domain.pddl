; Garden robot: carries watering cans between spots, fills them at a tap, waters plants.
; One full can waters one plant; then it has to be refilled.
(define (domain garden)
  (:requirements :strips :typing :negative-preconditions)
  (:types flower shrub - plant
          plant spot can - object)
  (:predicates
    (bot-at ?s - spot)
    (path ?s1 - spot ?s2 - spot)
    (grows-at ?p - plant ?s - spot)
    (tap-at ?s - spot)
    (can-at ?c - can ?s - spot)
    (carrying-can ?c - can)
    (can-full ?c - can)
    (watered ?p - plant))

  (:action go
    :parameters (?from - spot ?to - spot)
    :precondition (and (bot-at ?from) (path ?from ?to))
    :effect (and (bot-at ?to) (not (bot-at ?from))))

  (:action take-can
    :parameters (?c - can ?s - spot)
    :precondition (and (bot-at ?s) (can-at ?c ?s))
    :effect (and (carrying-can ?c) (not (can-at ?c ?s))))

  (:action put-can
    :parameters (?c - can ?s - spot)
    :precondition (and (bot-at ?s) (carrying-can ?c))
    :effect (and (can-at ?c ?s) (not (carrying-can ?c))))

  (:action fill-can
    :parameters (?c - can ?s - spot)
    :precondition (and (bot-at ?s) (tap-at ?s) (carrying-can ?c) (not (can-full ?c)))
    :effect (can-full ?c))

  (:action water
    :parameters (?p - plant ?c - can ?s - spot)
    :precondition (and (bot-at ?s) (grows-at ?p ?s) (carrying-can ?c) (can-full ?c))
    :effect (and (watered ?p) (not (can-full ?c)))))
