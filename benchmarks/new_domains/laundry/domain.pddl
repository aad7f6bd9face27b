; Laundry robot: moves garments between the laundry basket and the machines (one garment
; per machine), washes dirty garments in a washing machine, dries washed ones in a tumble
; dryer, and folds dried garments that are back in the basket.
; The :text templates are used in LLM prompts.
(define (domain laundry)
  (:requirements :strips :typing :negative-preconditions)
  (:types garment machine)
  (:predicates
    (in-hamper ?g - garment)               :text "{?g} is in the laundry basket"
    (loaded ?g - garment ?m - machine)     :text "{?g} is inside {?m}"
    (machine-free ?m - machine)            :text "{?m} is empty"
    (soiled ?g - garment)                  :text "{?g} is dirty"
    (laundered ?g - garment)               :text "{?g} has been washed"
    (tumble-dried ?g - garment)            :text "{?g} has been dried"
    (folded ?g - garment)                  :text "{?g} is folded"
    (is-washer ?m - machine)               :text "{?m} is a washing machine"
    (is-dryer ?m - machine)                :text "{?m} is a tumble dryer")

  (:skill load
    :parameters (?g - garment ?m - machine)
    :text "put {?g} from the basket into {?m}"
    :precondition (and (in-hamper ?g) (machine-free ?m))
    :effect (and (loaded ?g ?m) (not (in-hamper ?g)) (not (machine-free ?m))))

  (:skill unload
    :parameters (?g - garment ?m - machine)
    :text "take {?g} out of {?m} and put it in the basket"
    :precondition (loaded ?g ?m)
    :effect (and (in-hamper ?g) (machine-free ?m) (not (loaded ?g ?m))))

  (:skill wash
    :parameters (?g - garment ?m - machine)
    :text "run {?m} to wash {?g}"
    :precondition (and (loaded ?g ?m) (is-washer ?m) (soiled ?g))
    :effect (and (laundered ?g) (not (soiled ?g)) (not (tumble-dried ?g)) (not (folded ?g))))

  (:skill dry
    :parameters (?g - garment ?m - machine)
    :text "run {?m} to dry {?g}"
    :precondition (and (loaded ?g ?m) (is-dryer ?m) (laundered ?g) (not (tumble-dried ?g)))
    :effect (tumble-dried ?g))

  (:skill fold
    :parameters (?g - garment)
    :text "fold {?g}"
    :precondition (and (in-hamper ?g) (tumble-dried ?g) (not (folded ?g)))
    :effect (folded ?g)))
