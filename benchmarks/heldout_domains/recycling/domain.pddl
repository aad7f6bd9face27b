; Recycling robot: picks litter up off the floor and sorts it into lidded recycling bins;
; each bin only takes the materials it is meant for, and an item put in the wrong bin
; can be taken back out. A lid needs a free gripper to open.
; The :text templates are used in LLM prompts.
(define (domain recycling)
  (:requirements :strips :typing :negative-preconditions)
  (:types item bin)
  (:predicates
    (on-floor ?i - item)          :text "{?i} is lying on the floor"
    (carrying ?i - item)          :text "the robot is carrying {?i}"
    (gripper-free)                :text "the robot's gripper is empty"
    (in-bin ?i - item ?b - bin)   :text "{?i} is in {?b}"
    (lid-open ?b - bin)           :text "the lid of {?b} is open"
    (takes ?b - bin ?i - item)    :text "{?b} is the right bin for {?i}")

  (:skill pick-up
    :parameters (?i - item)
    :text "pick {?i} up off the floor"
    :precondition (and (on-floor ?i) (gripper-free))
    :effect (and (carrying ?i) (not (on-floor ?i)) (not (gripper-free))))

  (:skill toss
    :parameters (?i - item ?b - bin)
    :text "drop {?i} into {?b}"
    :precondition (and (carrying ?i) (lid-open ?b) (takes ?b ?i))
    :effect (and (in-bin ?i ?b) (gripper-free) (not (carrying ?i))))

  (:skill fish-out
    :parameters (?i - item ?b - bin)
    :text "take {?i} back out of {?b}"
    :precondition (and (in-bin ?i ?b) (lid-open ?b) (gripper-free))
    :effect (and (carrying ?i) (not (in-bin ?i ?b)) (not (gripper-free))))

  (:skill open-lid
    :parameters (?b - bin)
    :text "open the lid of {?b}"
    :precondition (and (gripper-free) (not (lid-open ?b)))
    :effect (lid-open ?b))

  (:skill close-lid
    :parameters (?b - bin)
    :text "close the lid of {?b}"
    :precondition (lid-open ?b)
    :effect (not (lid-open ?b))))
