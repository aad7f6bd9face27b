; Fire brigade. Firefighters board and leave fire engines, engines drive along connected
; streets, an engine fills its water tank at a location with a hydrant, a firefighter standing
; at a burning location next to an engine with a full tank puts the fire out (which empties the
; tank), and a firefighter at a location that is not on fire rescues a civilian trapped there.
(define (domain fire-brigade)
  (:requirements :strips :typing :negative-preconditions)
  (:types engine firefighter location civilian)
  (:predicates
    (engine-at ?e - engine ?l - location)
    (firefighter-at ?f - firefighter ?l - location)
    (on-board ?f - firefighter ?e - engine)
    (connected ?from - location ?to - location)
    (water-full ?e - engine)
    (hydrant-at ?l - location)
    (on-fire ?l - location)
    (trapped ?c - civilian ?l - location)
    (rescued ?c - civilian))

  (:action board
    :parameters (?f - firefighter ?e - engine ?l - location)
    :precondition (and (firefighter-at ?f ?l) (engine-at ?e ?l))
    :effect (and (on-board ?f ?e) (not (firefighter-at ?f ?l))))

  (:action alight
    :parameters (?f - firefighter ?e - engine ?l - location)
    :precondition (and (on-board ?f ?e) (engine-at ?e ?l))
    :effect (and (firefighter-at ?f ?l) (not (on-board ?f ?e))))

  (:action drive
    :parameters (?e - engine ?from - location ?to - location)
    :precondition (and (engine-at ?e ?from) (connected ?from ?to))
    :effect (and (engine-at ?e ?to) (not (engine-at ?e ?from))))

  (:action refill
    :parameters (?e - engine ?l - location)
    :precondition (and (engine-at ?e ?l) (hydrant-at ?l))
    :effect (water-full ?e))

  (:action extinguish
    :parameters (?f - firefighter ?e - engine ?l - location)
    :precondition (and (firefighter-at ?f ?l) (engine-at ?e ?l) (water-full ?e) (on-fire ?l))
    :effect (and (not (on-fire ?l)) (not (water-full ?e))))

  (:action rescue
    :parameters (?f - firefighter ?c - civilian ?l - location)
    :precondition (and (firefighter-at ?f ?l) (trapped ?c ?l) (not (on-fire ?l)))
    :effect (and (rescued ?c) (not (trapped ?c ?l)))))
