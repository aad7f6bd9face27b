; Sample-lab robot: goes between lab areas, picks up sample tubes, loads them into
; instruments (centrifuges, fridges, freezers) standing in those areas, spins them in
; a centrifuge, and takes them out again. The :text templates are used in LLM prompts.
(define (domain samplelab)
  (:requirements :strips :typing :negative-preconditions)
  (:types area tube instrument)
  (:predicates
    (robot-in ?a - area)                    :text "the robot is in {?a}"
    (tube-at ?t - tube ?a - area)           :text "{?t} is standing in a rack in {?a}"
    (gripping ?t - tube)                    :text "the robot is holding {?t}"
    (gripper-empty)                         :text "the robot's gripper is empty"
    (housed-in ?i - instrument ?a - area)   :text "{?i} stands in {?a}"
    (inside ?t - tube ?i - instrument)      :text "{?t} is loaded in {?i}"
    (spun ?t - tube)                        :text "{?t} has been centrifuged"
    (centrifuge ?i - instrument)            :text "{?i} is a centrifuge"
    (urgent ?t - tube)                      :text "{?t} is labelled urgent")

  (:skill go-to
    :parameters (?from - area ?to - area)
    :text "go from {?from} to {?to}"
    :precondition (robot-in ?from)
    :effect (and (robot-in ?to) (not (robot-in ?from))))

  (:skill pick-up
    :parameters (?t - tube ?a - area)
    :text "pick up {?t} from the rack in {?a}"
    :precondition (and (robot-in ?a) (tube-at ?t ?a) (gripper-empty))
    :effect (and (gripping ?t) (not (tube-at ?t ?a)) (not (gripper-empty))))

  (:skill set-down
    :parameters (?t - tube ?a - area)
    :text "put {?t} in the rack in {?a}"
    :precondition (and (robot-in ?a) (gripping ?t))
    :effect (and (tube-at ?t ?a) (gripper-empty) (not (gripping ?t))))

  (:skill load
    :parameters (?t - tube ?i - instrument ?a - area)
    :text "load {?t} into {?i} in {?a}"
    :precondition (and (robot-in ?a) (housed-in ?i ?a) (gripping ?t))
    :effect (and (inside ?t ?i) (gripper-empty) (not (gripping ?t))))

  (:skill unload
    :parameters (?t - tube ?i - instrument ?a - area)
    :text "take {?t} out of {?i} in {?a}"
    :precondition (and (robot-in ?a) (housed-in ?i ?a) (inside ?t ?i) (gripper-empty))
    :effect (and (gripping ?t) (not (inside ?t ?i)) (not (gripper-empty))))

  (:skill spin
    :parameters (?t - tube ?i - instrument ?a - area)
    :text "run {?i} in {?a} to spin {?t}"
    :precondition (and (robot-in ?a) (housed-in ?i ?a) (centrifuge ?i) (inside ?t ?i) (not (spun ?t)))
    :effect (spun ?t)))
