; Museum curator robot: walks between galleries pushing a trolley that holds one exhibit,
; lifts exhibits onto the trolley and sets them down, polishes exhibits standing on the
; floor, and puts polished exhibits on show (or takes them off show again).
; The :text templates are used in LLM prompts.
(define (domain museum)
  (:requirements :strips :typing :negative-preconditions)
  (:types gallery exhibit)
  (:predicates
    (curator-at ?g - gallery)                 :text "the curator robot is in {?g}"
    (sitting-in ?e - exhibit ?g - gallery)    :text "{?e} is set down on the floor of {?g}, not on show"
    (carrying ?e - exhibit)                   :text "{?e} is on the robot's trolley"
    (trolley-empty)                           :text "the robot's trolley is empty"
    (displayed ?e - exhibit ?g - gallery)     :text "{?e} is on show in {?g}"
    (polished ?e - exhibit)                   :text "{?e} has been polished"
    (fragile ?e - exhibit)                    :text "{?e} is fragile")

  (:skill walk
    :parameters (?from - gallery ?to - gallery)
    :text "walk with the trolley from {?from} to {?to}"
    :precondition (curator-at ?from)
    :effect (and (curator-at ?to) (not (curator-at ?from))))

  (:skill lift
    :parameters (?e - exhibit ?g - gallery)
    :text "lift {?e} from the floor of {?g} onto the trolley"
    :precondition (and (curator-at ?g) (sitting-in ?e ?g) (trolley-empty))
    :effect (and (carrying ?e) (not (sitting-in ?e ?g)) (not (trolley-empty))))

  (:skill set-down
    :parameters (?e - exhibit ?g - gallery)
    :text "set {?e} down from the trolley onto the floor of {?g}"
    :precondition (and (curator-at ?g) (carrying ?e))
    :effect (and (sitting-in ?e ?g) (trolley-empty) (not (carrying ?e))))

  (:skill polish
    :parameters (?e - exhibit ?g - gallery)
    :text "polish {?e} where it stands in {?g}"
    :precondition (and (curator-at ?g) (sitting-in ?e ?g) (not (polished ?e)))
    :effect (polished ?e))

  (:skill put-on-show
    :parameters (?e - exhibit ?g - gallery)
    :text "put {?e} from the trolley on show in {?g}"
    :precondition (and (curator-at ?g) (carrying ?e) (polished ?e))
    :effect (and (displayed ?e ?g) (trolley-empty) (not (carrying ?e))))

  (:skill take-off-show
    :parameters (?e - exhibit ?g - gallery)
    :text "take {?e} off show in {?g} and onto the trolley"
    :precondition (and (curator-at ?g) (displayed ?e ?g) (trolley-empty))
    :effect (and (carrying ?e) (not (displayed ?e ?g)) (not (trolley-empty)))))
