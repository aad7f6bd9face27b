; Bakery robot: takes batches of dough out of the walk-in fridge onto the work bench, leaves
; them to rise, preheats and switches off the ovens (an oven can only be switched off when it is
; empty), bakes a risen batch in a hot, empty oven, takes baked batches out onto the cooling
; rack, glazes them there and boxes a batch from the rack for a customer order. Each order takes
; one batch; a boxed batch leaves the rack.
; The :text templates are used in LLM prompts.
(define (domain bakery)
  (:requirements :strips :typing :negative-preconditions)
  (:types batch oven order)
  (:predicates
    (in-fridge ?b - batch)                   :text "{?b} is chilling in the walk-in fridge"
    (on-bench ?b - batch)                    :text "{?b} is on the work bench"
    (risen ?b - batch)                       :text "{?b} has risen"
    (oven-hot ?o - oven)                     :text "{?o} is preheated"
    (oven-empty ?o - oven)                   :text "{?o} has nothing in it"
    (baking-in ?b - batch ?o - oven)         :text "{?b} is baking in {?o}"
    (baked ?b - batch)                       :text "{?b} has been baked"
    (on-rack ?b - batch)                     :text "{?b} is on the cooling rack"
    (glazed ?b - batch)                      :text "{?b} has been glazed"
    (order-open ?r - order)                  :text "{?r} is still waiting to be filled"
    (boxed-for ?b - batch ?r - order)        :text "{?b} has been boxed up for {?r}")

  (:skill take-from-fridge
    :parameters (?b - batch)
    :text "take {?b} out of the walk-in fridge and put it on the work bench"
    :precondition (in-fridge ?b)
    :effect (and (on-bench ?b) (not (in-fridge ?b))))

  (:skill let-rise
    :parameters (?b - batch)
    :text "leave {?b} on the bench to rise"
    :precondition (and (on-bench ?b) (not (risen ?b)))
    :effect (risen ?b))

  (:skill preheat
    :parameters (?o - oven)
    :text "switch on {?o} and let it heat up"
    :precondition (not (oven-hot ?o))
    :effect (oven-hot ?o))

  (:skill switch-off
    :parameters (?o - oven)
    :text "switch off {?o}"
    :precondition (and (oven-hot ?o) (oven-empty ?o))
    :effect (not (oven-hot ?o)))

  (:skill put-in-oven
    :parameters (?b - batch ?o - oven)
    :text "slide {?b} from the bench into {?o}"
    :precondition (and (on-bench ?b) (risen ?b) (oven-hot ?o) (oven-empty ?o))
    :effect (and (baking-in ?b ?o) (not (on-bench ?b)) (not (oven-empty ?o))))

  (:skill take-out-of-oven
    :parameters (?b - batch ?o - oven)
    :text "take {?b} out of {?o} and set it on the cooling rack"
    :precondition (baking-in ?b ?o)
    :effect (and (baked ?b) (on-rack ?b) (oven-empty ?o) (not (baking-in ?b ?o))))

  (:skill glaze
    :parameters (?b - batch)
    :text "brush a glaze over {?b} on the cooling rack"
    :precondition (and (on-rack ?b) (not (glazed ?b)))
    :effect (glazed ?b))

  (:skill box-up
    :parameters (?b - batch ?r - order)
    :text "box up {?b} from the cooling rack for {?r}"
    :precondition (and (on-rack ?b) (order-open ?r))
    :effect (and (boxed-for ?b ?r) (not (on-rack ?b)) (not (order-open ?r)))))
