; Marina dock robot with a boat crane. Boats are stored on dry-rack slots or float moored at
; berths; the crane holds one boat at a time and moves boats between free rack slots and free
; berths. A covered boat cannot be put in the water. On the rack a boat's cover can be put on or
; taken off and a fouled hull can be scrubbed (not while covered); a boat moored at a berth with
; a fuel pump can have its tank filled.
(define (domain marina)
  (:requirements :strips :typing :negative-preconditions)
  (:types boat slot berth)
  (:predicates
    (on_rack ?b - boat ?s - slot)
    (slot_empty ?s - slot)
    (moored_at ?b - boat ?m - berth)
    (berth_free ?m - berth)
    (crane_holding ?b - boat)
    (crane_free)
    (has_fuel_pump ?m - berth)
    (tank_full ?b - boat)
    (hull_fouled ?b - boat)
    (covered ?b - boat))

  (:action lift_off_rack
    :parameters (?b - boat ?s - slot)
    :precondition (and (on_rack ?b ?s) (crane_free))
    :effect (and (crane_holding ?b) (slot_empty ?s) (not (on_rack ?b ?s)) (not (crane_free))))

  (:action set_on_rack
    :parameters (?b - boat ?s - slot)
    :precondition (and (crane_holding ?b) (slot_empty ?s))
    :effect (and (on_rack ?b ?s) (crane_free) (not (crane_holding ?b)) (not (slot_empty ?s))))

  (:action lower_into_berth
    :parameters (?b - boat ?m - berth)
    :precondition (and (crane_holding ?b) (berth_free ?m) (not (covered ?b)))
    :effect (and (moored_at ?b ?m) (crane_free) (not (crane_holding ?b)) (not (berth_free ?m))))

  (:action haul_out
    :parameters (?b - boat ?m - berth)
    :precondition (and (moored_at ?b ?m) (crane_free))
    :effect (and (crane_holding ?b) (berth_free ?m) (not (moored_at ?b ?m)) (not (crane_free))))

  (:action fill_tank
    :parameters (?b - boat ?m - berth)
    :precondition (and (moored_at ?b ?m) (has_fuel_pump ?m) (not (tank_full ?b)))
    :effect (tank_full ?b))

  (:action scrub_hull
    :parameters (?b - boat ?s - slot)
    :precondition (and (on_rack ?b ?s) (hull_fouled ?b) (not (covered ?b)))
    :effect (not (hull_fouled ?b)))

  (:action put_cover_on
    :parameters (?b - boat ?s - slot)
    :precondition (and (on_rack ?b ?s) (not (covered ?b)))
    :effect (covered ?b))

  (:action take_cover_off
    :parameters (?b - boat ?s - slot)
    :precondition (and (on_rack ?b ?s) (covered ?b))
    :effect (not (covered ?b))))
