; hall_1 links ward_a, ward_b and pharmacy; chargers in hall_1 and ward_a.
; cart1 and the urgent meds_1 are in the pharmacy, linen_1 in ward_a. Robot in hall_1, charged.
(define (problem hosp1)
  (:domain hospital)
  (:instruction "Load meds_1 onto cart1.")
  (:objects hall_1 ward_a ward_b pharmacy - ward
            cart1 - cart
            meds_1 linen_1 - supply)
  (:init (robot-at hall_1) (is-charged)
         (is-linked hall_1 ward_a) (is-linked ward_a hall_1)
         (is-linked hall_1 ward_b) (is-linked ward_b hall_1)
         (is-linked hall_1 pharmacy) (is-linked pharmacy hall_1)
         (has-charger hall_1) (has-charger ward_a)
         (cart-at cart1 pharmacy)
         (supply-at meds_1 pharmacy) (supply-at linen_1 ward_a)
         (is-urgent meds_1))
  (:goal (supply-on meds_1 cart1)))
