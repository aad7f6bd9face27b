; Friday: the lager is weighed out, both kettles are empty. The red ale is fermenting in
; fermenter_2, fermenter_1 is dirty, fermenter_3 is clean. cask_1 holds the bitter and is on
; tap at the bar; cask_2 and cask_3 are empty.
(define (problem brew3)
  (:domain craft_brewery)
  (:instruction "Clean fermenter_1.")
  (:objects lager red_ale bitter - batch
            main_kettle pilot_kettle - kettle
            fermenter_1 fermenter_2 fermenter_3 - fermenter
            cask_1 cask_2 cask_3 - keg)
  (:init (ingredients_ready lager)
         (kettle_free main_kettle) (kettle_free pilot_kettle)
         (fermenting_in red_ale fermenter_2) (fermenter_dirty fermenter_1) (fermenter_clean fermenter_3)
         (kegged_in bitter cask_1) (on_tap cask_1)
         (keg_empty cask_2) (keg_empty cask_3))
  (:goal (fermenter_clean fermenter_1)))
