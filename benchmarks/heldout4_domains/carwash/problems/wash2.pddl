; A muddy SUV already sits in bay one; a muddy coupe and a clean pickup wait outside; bay two is free; one tin of wax.
(define (problem wash2)
  (:domain carwash)
  (:instruction "Give the clean pickup a wax and return it to its owner.")
  (:objects silver-suv green-coupe white-pickup - car
            bay-one bay-two - bay
            carnauba-wax - wax)
  (:init (car-in-bay silver-suv bay-one) (muddy silver-suv)
         (car-waiting green-coupe) (muddy green-coupe)
         (car-waiting white-pickup)
         (bay-free bay-two)
         (wax-on-shelf carnauba-wax))
  (:goal (and (waxed-with white-pickup carnauba-wax) (handed-back white-pickup))))
