; The black sedan is rinsed but still wet in bay two; a muddy taxi and a muddy minivan wait outside;
; bay one is free; carnauba and ceramic wax on the shelf.
(define (problem wash3)
  (:domain carwash)
  (:instruction "Dry off the black sedan and let its owner have it back.")
  (:objects black-sedan yellow-taxi orange-minivan - car
            bay-one bay-two - bay
            carnauba-wax ceramic-wax - wax)
  (:init (car-in-bay black-sedan bay-two) (wet black-sedan)
         (car-waiting yellow-taxi) (muddy yellow-taxi)
         (car-waiting orange-minivan) (muddy orange-minivan)
         (bay-free bay-one)
         (wax-on-shelf carnauba-wax) (wax-on-shelf ceramic-wax))
  (:goal (handed-back black-sedan)))
