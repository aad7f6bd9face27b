; Bartender robot: ices empty glasses, pours one beverage into each glass, stirs drinks,
; garnishes them with toppings from the garnish tray (each topping is used once), and serves them.
; A served glass is with the guest and cannot be changed any more.
; The :text templates are used in LLM prompts.
(define (domain bar)
  (:requirements :strips :typing :negative-preconditions)
  (:types glass beverage topping)
  (:predicates
    (glass-empty ?g - glass)                    :text "{?g} is empty"
    (holds-drink ?g - glass ?b - beverage)      :text "{?g} contains {?b}"
    (iced ?g - glass)                           :text "{?g} has ice in it"
    (stirred ?g - glass)                        :text "the drink in {?g} has been stirred"
    (in-tray ?t - topping)                      :text "{?t} is on the garnish tray"
    (decorated ?g - glass ?t - topping)         :text "{?g} is garnished with {?t}"
    (served ?g - glass)                         :text "{?g} has been served to the guest")

  (:skill add-ice
    :parameters (?g - glass)
    :text "put ice cubes into {?g}"
    :precondition (and (glass-empty ?g) (not (iced ?g)) (not (served ?g)))
    :effect (iced ?g))

  (:skill pour
    :parameters (?b - beverage ?g - glass)
    :text "pour {?b} into {?g}"
    :precondition (and (glass-empty ?g) (not (served ?g)))
    :effect (and (holds-drink ?g ?b) (not (glass-empty ?g))))

  (:skill stir
    :parameters (?g - glass)
    :text "stir the drink in {?g}"
    :precondition (and (not (glass-empty ?g)) (not (stirred ?g)) (not (served ?g)))
    :effect (stirred ?g))

  (:skill garnish
    :parameters (?g - glass ?t - topping)
    :text "garnish {?g} with {?t} from the tray"
    :precondition (and (not (glass-empty ?g)) (in-tray ?t) (not (served ?g)))
    :effect (and (decorated ?g ?t) (not (in-tray ?t))))

  (:skill serve
    :parameters (?g - glass)
    :text "serve {?g} to the guest"
    :precondition (and (not (glass-empty ?g)) (not (served ?g)))
    :effect (served ?g)))
