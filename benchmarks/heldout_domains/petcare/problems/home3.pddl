; The robot holds the full blue bowl. A hamster eats on the cage shelf and a beagle, already
; fed, on the back porch. The empty tiny dish is on the kitchen floor.
(define (problem home3)
  (:domain petcare)
  (:instruction "Feed the hamster.")
  (:objects hamster beagle - pet
            blue-bowl tiny-dish - bowl
            cage-shelf back-porch kitchen-floor - spot)
  (:init (holding-bowl blue-bowl) (bowl-full blue-bowl)
         (feeding-spot hamster cage-shelf) (feeding-spot beagle back-porch)
         (pet-fed beagle)
         (bowl-at tiny-dish kitchen-floor))
  (:goal (pet-fed hamster)))
