; Brewery robot: mashes a batch whose grain and hops are weighed out in an empty kettle and
; boils it, chills the boiled wort into a clean fermenter (the kettle is then free again),
; racks a fermented batch off into an empty keg (the fermenter is left dirty), scrubs and
; sanitises dirty fermenters, hooks full kegs up to the bar taps and serves a tapped keg until
; it runs dry (the keg is then empty and off the taps). A fermenter holding a batch is neither
; clean nor dirty.
; The :text templates are used in LLM prompts.
(define (domain craft_brewery)
  (:requirements :strips :typing :negative-preconditions)
  (:types batch kettle fermenter keg)
  (:predicates
    (ingredients_ready ?b - batch)           :text "the grain and hops for {?b} are weighed out and waiting"
    (boiling_in ?b - batch ?k - kettle)      :text "{?b} is on the boil in {?k}"
    (kettle_free ?k - kettle)                :text "{?k} is empty"
    (fermenting_in ?b - batch ?f - fermenter) :text "{?b} is fermenting in {?f}"
    (fermenter_clean ?f - fermenter)         :text "{?f} is clean and sanitised"
    (fermenter_dirty ?f - fermenter)         :text "{?f} still has yeast and trub in it and needs cleaning"
    (kegged_in ?b - batch ?g - keg)          :text "{?b} has been racked into {?g}"
    (keg_empty ?g - keg)                     :text "{?g} is empty"
    (on_tap ?g - keg)                        :text "{?g} is hooked up to the bar taps")

  (:skill mash_in
    :parameters (?b - batch ?k - kettle)
    :text "mash {?b} in {?k} and bring it to the boil"
    :precondition (and (ingredients_ready ?b) (kettle_free ?k))
    :effect (and (boiling_in ?b ?k) (not (kettle_free ?k)) (not (ingredients_ready ?b))))

  (:skill transfer_to_fermenter
    :parameters (?b - batch ?k - kettle ?f - fermenter)
    :text "chill the wort of {?b} from {?k} and pitch it into {?f} with yeast"
    :precondition (and (boiling_in ?b ?k) (fermenter_clean ?f))
    :effect (and (fermenting_in ?b ?f) (kettle_free ?k) (not (boiling_in ?b ?k)) (not (fermenter_clean ?f))))

  (:skill rack_to_keg
    :parameters (?b - batch ?f - fermenter ?g - keg)
    :text "rack {?b} off {?f} into {?g}"
    :precondition (and (fermenting_in ?b ?f) (keg_empty ?g))
    :effect (and (kegged_in ?b ?g) (fermenter_dirty ?f) (not (fermenting_in ?b ?f)) (not (keg_empty ?g))))

  (:skill clean_fermenter
    :parameters (?f - fermenter)
    :text "scrub out and sanitise {?f}"
    :precondition (fermenter_dirty ?f)
    :effect (and (fermenter_clean ?f) (not (fermenter_dirty ?f))))

  (:skill tap_keg
    :parameters (?b - batch ?g - keg)
    :text "hook {?g} of {?b} up to the bar taps"
    :precondition (and (kegged_in ?b ?g) (not (on_tap ?g)))
    :effect (on_tap ?g))

  (:skill finish_keg
    :parameters (?b - batch ?g - keg)
    :text "serve {?b} from {?g} until the keg runs dry"
    :precondition (and (kegged_in ?b ?g) (on_tap ?g))
    :effect (and (keg_empty ?g) (not (kegged_in ?b ?g)) (not (on_tap ?g)))))
