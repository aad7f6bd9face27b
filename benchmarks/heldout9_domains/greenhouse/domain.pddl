; Greenhouse robot: plants a plant from the nursery into an empty bed (or digs it up again,
; back into the nursery), fills a watering can, waters a planted plant with a full can (which
; empties it), and prunes a planted plant. Some plants flower. A bed holds one plant.
; The :text templates are used in LLM prompts.
(define (domain greenhouse)
  (:requirements :strips :typing)
  (:types plant bed watering-can)
  (:predicates
    (in-nursery ?p - plant)              :text "{?p} is waiting in the nursery"
    (planted ?p - plant ?b - bed)        :text "{?p} is planted in {?b}"
    (bed-empty ?b - bed)                 :text "{?b} is empty and has room for a plant"
    (watered ?p - plant)                 :text "{?p} has been watered"
    (pruned ?p - plant)                  :text "{?p} has been pruned"
    (can-full ?c - watering-can)         :text "{?c} is full of water"
    (can-empty ?c - watering-can)        :text "{?c} is empty"
    (flowering ?p - plant)               :text "{?p} is a flowering plant")

  (:action plant-in-bed
    :parameters (?p - plant ?b - bed)
    :text "plant {?p} from the nursery in {?b}"
    :precondition (and (in-nursery ?p) (bed-empty ?b))
    :effect (and (planted ?p ?b) (not (in-nursery ?p)) (not (bed-empty ?b))))

  (:action dig-up
    :parameters (?p - plant ?b - bed)
    :text "dig {?p} up out of {?b} and take it back to the nursery"
    :precondition (planted ?p ?b)
    :effect (and (in-nursery ?p) (bed-empty ?b) (not (planted ?p ?b))))

  (:action fill-can
    :parameters (?c - watering-can)
    :text "fill {?c} at the tap"
    :precondition (can-empty ?c)
    :effect (and (can-full ?c) (not (can-empty ?c))))

  (:action water-plant
    :parameters (?p - plant ?b - bed ?c - watering-can)
    :text "water {?p} in {?b} using {?c}"
    :precondition (and (planted ?p ?b) (can-full ?c))
    :effect (and (watered ?p) (can-empty ?c) (not (can-full ?c))))

  (:action prune
    :parameters (?p - plant ?b - bed)
    :text "prune {?p} growing in {?b}"
    :precondition (planted ?p ?b)
    :effect (pruned ?p)))
