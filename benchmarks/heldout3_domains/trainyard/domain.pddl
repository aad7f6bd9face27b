; Train yard: a shunting locomotive drives along linked tracks, hitches one wagon at a
; time and hauls it to another track, then unhitches it. Cargo is loaded into or unloaded
; from a wagon standing on the same track as the locomotive.
(define (domain trainyard)
  (:requirements :strips :typing :negative-preconditions)
  (:types track wagon cargo)
  (:predicates
    (loco_at ?t - track)
    (track_link ?t1 - track ?t2 - track)
    (wagon_at ?w - wagon ?t - track)
    (hitched ?w - wagon)
    (loco_free)
    (cargo_at ?c - cargo ?t - track)
    (cargo_in ?c - cargo ?w - wagon))

  (:skill drive
    :parameters (?from - track ?to - track)
    :precondition (and (loco_at ?from) (track_link ?from ?to) (loco_free))
    :effect (and (loco_at ?to) (not (loco_at ?from))))

  (:skill haul
    :parameters (?w - wagon ?from - track ?to - track)
    :precondition (and (loco_at ?from) (track_link ?from ?to) (hitched ?w) (wagon_at ?w ?from))
    :effect (and (loco_at ?to) (wagon_at ?w ?to) (not (loco_at ?from)) (not (wagon_at ?w ?from))))

  (:skill hitch
    :parameters (?w - wagon ?t - track)
    :precondition (and (loco_at ?t) (wagon_at ?w ?t) (loco_free))
    :effect (and (hitched ?w) (not (loco_free))))

  (:skill unhitch
    :parameters (?w - wagon)
    :precondition (hitched ?w)
    :effect (and (loco_free) (not (hitched ?w))))

  (:skill load_cargo
    :parameters (?c - cargo ?w - wagon ?t - track)
    :precondition (and (loco_at ?t) (wagon_at ?w ?t) (cargo_at ?c ?t))
    :effect (and (cargo_in ?c ?w) (not (cargo_at ?c ?t))))

  (:skill unload_cargo
    :parameters (?c - cargo ?w - wagon ?t - track)
    :precondition (and (loco_at ?t) (wagon_at ?w ?t) (cargo_in ?c ?w))
    :effect (and (cargo_at ?c ?t) (not (cargo_in ?c ?w)))))
