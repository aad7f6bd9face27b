; store_0 - hall_1; hall_1 links ward_a and ward_b; ward_b - icu_1. Chargers in hall_1,
; ward_b and icu_1. cart1 and the urgent meds_1 are in store_0; cart2 (carrying linen_1)
; is in ward_b; meds_2 is in icu_1. The robot is in store_0, charged.
(define (problem hosp3)
  (:domain hospital)
  (:instruction "Bring meds_1 to icu_1.")
  (:objects store_0 hall_1 ward_a ward_b icu_1 - ward
            cart1 cart2 - cart
            meds_1 meds_2 linen_1 - supply)
  (:init (robot-at store_0) (is-charged)
         (is-linked store_0 hall_1) (is-linked hall_1 store_0)
         (is-linked hall_1 ward_a) (is-linked ward_a hall_1)
         (is-linked hall_1 ward_b) (is-linked ward_b hall_1)
         (is-linked ward_b icu_1) (is-linked icu_1 ward_b)
         (has-charger hall_1) (has-charger ward_b) (has-charger icu_1)
         (cart-at cart1 store_0) (cart-at cart2 ward_b)
         (supply-at meds_1 store_0) (supply-at meds_2 icu_1) (supply-on linen_1 cart2)
         (is-urgent meds_1))
  (:goal (supply-at meds_1 icu_1)))
