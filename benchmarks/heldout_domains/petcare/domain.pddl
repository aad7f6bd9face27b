; Pet-care robot: carries food bowls around the house, fills the bowl it is holding from
; its food hopper, and serves a full bowl to a pet at the spot where that pet eats
; (serving empties the bowl).
(define (domain petcare)
  (:requirements :strips :typing :negative-preconditions)
  (:types pet bowl spot)
  (:predicates
    (bowl-at ?b - bowl ?s - spot)
    (holding-bowl ?b - bowl)
    (hands-free)
    (bowl-full ?b - bowl)
    (pet-fed ?p - pet)
    (feeding-spot ?p - pet ?s - spot))

  (:skill pick-up-bowl
    :parameters (?b - bowl ?s - spot)
    :precondition (and (bowl-at ?b ?s) (hands-free))
    :effect (and (holding-bowl ?b) (not (bowl-at ?b ?s)) (not (hands-free))))

  (:skill set-down-bowl
    :parameters (?b - bowl ?s - spot)
    :precondition (holding-bowl ?b)
    :effect (and (bowl-at ?b ?s) (hands-free) (not (holding-bowl ?b))))

  (:skill fill-bowl
    :parameters (?b - bowl)
    :precondition (and (holding-bowl ?b) (not (bowl-full ?b)))
    :effect (bowl-full ?b))

  (:skill serve-pet
    :parameters (?p - pet ?b - bowl ?s - spot)
    :precondition (and (bowl-at ?b ?s) (feeding-spot ?p ?s) (bowl-full ?b) (not (pet-fed ?p)))
    :effect (and (pet-fed ?p) (not (bowl-full ?b)))))
