(define (problem gh1)
  (:domain greenhouse)
  (:objects tomato-seedling basil-pot red-rose fern-cutting - plant
            east-bed west-bed herb-bed - bed
            tin-can - watering-can)
  (:init (planted basil-pot herb-bed)
         (in-nursery tomato-seedling) (in-nursery red-rose) (in-nursery fern-cutting)
         (bed-empty east-bed) (bed-empty west-bed)
         (can-empty tin-can)
         (flowering red-rose))
  (:goal (and (planted tomato-seedling east-bed) (watered tomato-seedling))))
