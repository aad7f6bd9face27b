; Two cars in the queue (the hatchback is muddy), both bays free, two tins of wax on the shelf.
(define (problem wash1)
  (:domain carwash)
  (:instruction "Wash the red hatchback.")
  (:objects red-hatchback blue-van - car
            bay-one bay-two - bay
            carnauba-wax ceramic-wax - wax)
  (:init (car-waiting red-hatchback) (car-waiting blue-van) (muddy red-hatchback)
         (bay-free bay-one) (bay-free bay-two)
         (wax-on-shelf carnauba-wax) (wax-on-shelf ceramic-wax))
  (:goal (and (not (muddy red-hatchback)) (not (wet red-hatchback)))))
