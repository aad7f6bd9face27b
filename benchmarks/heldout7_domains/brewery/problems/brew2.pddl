; Mid-week: the IPA is on the boil in the big kettle, the small kettle is empty. The wheat
; beer is fermenting in the tall fermenter, the short fermenter was left dirty. The saison
; is weighed out. keg_c holds last month's porter (not yet on tap); keg_a and keg_b are empty.
(define (problem brew2)
  (:domain craft_brewery)
  (:instruction "Rack the wheat beer into keg_a.")
  (:objects ipa wheat_beer porter saison - batch
            big_kettle small_kettle - kettle
            tall_fermenter short_fermenter - fermenter
            keg_a keg_b keg_c - keg)
  (:init (boiling_in ipa big_kettle) (kettle_free small_kettle)
         (fermenting_in wheat_beer tall_fermenter) (fermenter_dirty short_fermenter)
         (ingredients_ready saison)
         (kegged_in porter keg_c) (keg_empty keg_a) (keg_empty keg_b))
  (:goal (kegged_in wheat_beer keg_a)))
