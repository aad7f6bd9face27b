; Brew day: the pale ale and the oatmeal stout are both weighed out, the copper kettle is
; empty, both fermenters are clean and both kegs are empty.
(define (problem brew1)
  (:domain craft_brewery)
  (:instruction "Mash the pale ale in the copper kettle.")
  (:objects pale_ale oatmeal_stout - batch
            copper_kettle - kettle
            fermenter_1 fermenter_2 - fermenter
            keg_1 keg_2 - keg)
  (:init (ingredients_ready pale_ale) (ingredients_ready oatmeal_stout)
         (kettle_free copper_kettle)
         (fermenter_clean fermenter_1) (fermenter_clean fermenter_2)
         (keg_empty keg_1) (keg_empty keg_2))
  (:goal (boiling_in pale_ale copper_kettle)))
