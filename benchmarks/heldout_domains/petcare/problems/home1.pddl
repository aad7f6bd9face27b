; A tabby cat that eats in the laundry room and a beagle that eats on the back porch.
; The red bowl is on the kitchen floor, the steel bowl on the back porch; both empty.
(define (problem home1)
  (:domain petcare)
  (:instruction "Feed the beagle.")
  (:objects tabby-cat beagle - pet
            red-bowl steel-bowl - bowl
            kitchen-floor laundry-room back-porch - spot)
  (:init (hands-free)
         (feeding-spot tabby-cat laundry-room) (feeding-spot beagle back-porch)
         (bowl-at red-bowl kitchen-floor) (bowl-at steel-bowl back-porch))
  (:goal (pet-fed beagle)))
