(define (problem gh2)
  (:domain greenhouse)
  (:objects white-lily mint-sprig chili-plant - plant
            north-bed south-bed corner-bed - bed
            blue-can green-can - watering-can)
  (:init (planted chili-plant north-bed) (watered chili-plant)
         (in-nursery mint-sprig) (in-nursery white-lily)
         (bed-empty south-bed) (bed-empty corner-bed)
         (can-full blue-can) (can-empty green-can)
         (flowering white-lily))
  (:goal (and (planted white-lily south-bed) (watered white-lily))))
