; pharmacy - hall_1, and hall_1 links ward_c and ward_d; chargers in pharmacy and hall_1.
; cart1 (carrying meds_1) and the urgent meds_2 are in the pharmacy; cart2 (carrying
; linen_3) is in ward_d. The robot is in the pharmacy with a flat battery.
(define (problem hosp2)
  (:domain hospital)
  (:instruction "Push cart1 to ward_c.")
  (:objects pharmacy hall_1 ward_c ward_d - ward
            cart1 cart2 - cart
            meds_1 meds_2 linen_3 - supply)
  (:init (robot-at pharmacy)
         (is-linked pharmacy hall_1) (is-linked hall_1 pharmacy)
         (is-linked hall_1 ward_c) (is-linked ward_c hall_1)
         (is-linked hall_1 ward_d) (is-linked ward_d hall_1)
         (has-charger pharmacy) (has-charger hall_1)
         (cart-at cart1 pharmacy) (cart-at cart2 ward_d)
         (supply-on meds_1 cart1) (supply-at meds_2 pharmacy) (supply-on linen_3 cart2)
         (is-urgent meds_2))
  (:goal (cart-at cart1 ward_c)))
