; Hotel housekeeping robot. The robot moves between adjacent locations (guest rooms open off the
; hallway) and can only enter a location whose door is open; it opens and closes room doors from
; an adjacent location. It picks up supplies where they lie and carries them on its cart, drops
; them off anywhere, makes a bed with a set of fresh linen it carries (the linen stays on the bed),
; and empties full trash bins.
(define (domain housekeeping)
  (:requirements :strips :typing :negative-preconditions)
  (:types location robot supply - object
          room - location
          linen - supply)
  (:predicates
    (robot_at ?b - robot ?l - location)
    (next_to ?a - location ?b - location)
    (door_open ?l - location)
    (item_at ?s - supply ?l - location)
    (carrying ?b - robot ?s - supply)
    (bed_made ?r - room)
    (trash_full ?r - room))

  (:action go_to
    :parameters (?b - robot ?from - location ?to - location)
    :precondition (and (robot_at ?b ?from) (next_to ?from ?to) (door_open ?to))
    :effect (and (robot_at ?b ?to) (not (robot_at ?b ?from))))

  (:action open_door
    :parameters (?b - robot ?from - location ?r - room)
    :precondition (and (robot_at ?b ?from) (next_to ?from ?r) (not (door_open ?r)))
    :effect (door_open ?r))

  (:action close_door
    :parameters (?b - robot ?from - location ?r - room)
    :precondition (and (robot_at ?b ?from) (next_to ?from ?r) (door_open ?r))
    :effect (not (door_open ?r)))

  (:action pick_up_supply
    :parameters (?b - robot ?s - supply ?l - location)
    :precondition (and (robot_at ?b ?l) (item_at ?s ?l))
    :effect (and (carrying ?b ?s) (not (item_at ?s ?l))))

  (:action drop_off_supply
    :parameters (?b - robot ?s - supply ?l - location)
    :precondition (and (robot_at ?b ?l) (carrying ?b ?s))
    :effect (and (item_at ?s ?l) (not (carrying ?b ?s))))

  (:action make_bed
    :parameters (?b - robot ?r - room ?sheets - linen)
    :precondition (and (robot_at ?b ?r) (carrying ?b ?sheets) (not (bed_made ?r)))
    :effect (and (bed_made ?r) (not (carrying ?b ?sheets))))

  (:action empty_trash
    :parameters (?b - robot ?r - room)
    :precondition (and (robot_at ?b ?r) (trash_full ?r))
    :effect (not (trash_full ?r))))
