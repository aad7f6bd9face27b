; Observatory robot: takes the dust cover off a telescope (or puts it back on), mounts a
; camera from the storage cabinet onto a telescope's free camera port (or takes it off again,
; back into the cabinet), slews an uncovered telescope from the sky target it points at to
; another, and takes an exposure of the target a telescope points at with a camera mounted
; on it. A telescope has one camera port; it always points at exactly one target.
; The :text templates are used in LLM prompts.
(define (domain observatory)
  (:requirements :strips :typing)
  (:types telescope camera sky_target)
  (:predicates
    (covered ?t - telescope)                     :text "{?t} has its dust cover on"
    (uncovered ?t - telescope)                   :text "{?t} has its dust cover off and can see the sky"
    (camera_on ?c - camera ?t - telescope)       :text "{?c} is mounted on {?t}"
    (camera_stowed ?c - camera)                  :text "{?c} is put away in the storage cabinet"
    (port_free ?t - telescope)                   :text "the camera port of {?t} is free"
    (aimed_at ?t - telescope ?s - sky_target)    :text "{?t} is pointed at {?s}"
    (photographed ?s - sky_target)               :text "an image of {?s} has been taken")

  (:action open_cover
    :parameters (?t - telescope)
    :text "take the dust cover off {?t}"
    :precondition (covered ?t)
    :effect (and (uncovered ?t) (not (covered ?t))))

  (:action close_cover
    :parameters (?t - telescope)
    :text "put the dust cover back on {?t}"
    :precondition (uncovered ?t)
    :effect (and (covered ?t) (not (uncovered ?t))))

  (:action mount_camera
    :parameters (?c - camera ?t - telescope)
    :text "take {?c} out of the cabinet and mount it on {?t}"
    :precondition (and (camera_stowed ?c) (port_free ?t))
    :effect (and (camera_on ?c ?t) (not (camera_stowed ?c)) (not (port_free ?t))))

  (:action unmount_camera
    :parameters (?c - camera ?t - telescope)
    :text "take {?c} off {?t} and put it back in the cabinet"
    :precondition (camera_on ?c ?t)
    :effect (and (camera_stowed ?c) (port_free ?t) (not (camera_on ?c ?t))))

  (:action slew
    :parameters (?t - telescope ?from - sky_target ?to - sky_target)
    :text "slew {?t} from {?from} over to {?to}"
    :precondition (and (uncovered ?t) (aimed_at ?t ?from))
    :effect (and (aimed_at ?t ?to) (not (aimed_at ?t ?from))))

  (:action take_exposure
    :parameters (?c - camera ?t - telescope ?s - sky_target)
    :text "take an exposure of {?s} with {?c} through {?t}"
    :precondition (and (camera_on ?c ?t) (uncovered ?t) (aimed_at ?t ?s))
    :effect (photographed ?s)))
