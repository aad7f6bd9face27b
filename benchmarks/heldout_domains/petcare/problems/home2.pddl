; A tabby cat (eats on the kitchen floor), a parrot (at the birdcage) and an old labrador
; (in the hallway). The red bowl on the kitchen floor is full; the seed dish (kitchen
; floor) and the blue bowl (hallway) are empty.
(define (problem home2)
  (:domain petcare)
  (:instruction "Feed the parrot.")
  (:objects tabby-cat parrot old-labrador - pet
            red-bowl blue-bowl seed-dish - bowl
            kitchen-floor birdcage hallway - spot)
  (:init (hands-free)
         (feeding-spot tabby-cat kitchen-floor) (feeding-spot parrot birdcage)
         (feeding-spot old-labrador hallway)
         (bowl-at red-bowl kitchen-floor) (bowl-full red-bowl)
         (bowl-at seed-dish kitchen-floor) (bowl-at blue-bowl hallway))
  (:goal (pet-fed parrot)))
