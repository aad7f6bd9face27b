; Kitchen robot: takes ingredients from where they are kept, chops them on a chopping
; surface, and cooks them on a hob or in an oven once that is switched on.
; The :text templates are used in LLM prompts.
(define (domain kitchen)
  (:requirements :strips :typing :negative-preconditions)
  (:types ingredient place)
  (:predicates
    (stored-in ?i - ingredient ?p - place) :text "{?i} is at {?p}"
    (gripping ?i - ingredient)             :text "the robot is holding {?i}"
    (hands-empty)                          :text "the robot's hands are empty"
    (chopped ?i - ingredient)              :text "{?i} has been chopped"
    (cooked ?i - ingredient)               :text "{?i} has been cooked"
    (cutting-spot ?p - place)              :text "{?p} is a surface for chopping on"
    (heat-spot ?p - place)                 :text "{?p} can heat food"
    (burner-lit ?p - place)                :text "{?p} is switched on")

  (:skill take-out
    :parameters (?i - ingredient ?p - place)
    :text "take {?i} from {?p}"
    :precondition (and (stored-in ?i ?p) (hands-empty))
    :effect (and (gripping ?i) (not (stored-in ?i ?p)) (not (hands-empty))))

  (:skill put-at
    :parameters (?i - ingredient ?p - place)
    :text "put {?i} down at {?p}"
    :precondition (gripping ?i)
    :effect (and (stored-in ?i ?p) (hands-empty) (not (gripping ?i))))

  (:skill chop
    :parameters (?i - ingredient ?p - place)
    :text "chop {?i} on {?p}"
    :precondition (and (stored-in ?i ?p) (cutting-spot ?p) (hands-empty) (not (chopped ?i)))
    :effect (chopped ?i))

  (:skill cook
    :parameters (?i - ingredient ?p - place)
    :text "cook {?i} on {?p}"
    :precondition (and (stored-in ?i ?p) (heat-spot ?p) (burner-lit ?p) (not (cooked ?i)))
    :effect (cooked ?i))

  (:skill light-burner
    :parameters (?p - place)
    :text "switch on {?p}"
    :precondition (and (heat-spot ?p) (not (burner-lit ?p)))
    :effect (burner-lit ?p)))
