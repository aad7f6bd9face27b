; Transfer bags: bag-4 (tagged for af88) and bag-5 (tagged for kl12) came off an arriving
; plane and sit at the transfer belt, unscreened; bag-6 is already screened and tagged for
; af88, sitting in cart-3 at the x-ray room. The transfer belt has its own scanner.
; af88 is at gate-b2, kl12 at gate-b5. Roads: transfer-belt - xray-room - gate-b2 - gate-b5.
(define (problem bags2)
  (:domain baggage-handling)
  (:instruction "Screen bag-4.")
  (:objects bag-4 bag-5 bag-6 - bag
            cart-3 cart-4 - cart
            transfer-belt xray-room gate-b2 gate-b5 - place
            af88 kl12 - flight)
  (:init (bag-at bag-4 transfer-belt) (bag-at bag-5 transfer-belt) (in-cart bag-6 cart-3)
         (tagged-for bag-4 af88) (tagged-for bag-5 kl12) (tagged-for bag-6 af88)
         (screened bag-6)
         (has-scanner transfer-belt) (has-scanner xray-room)
         (cart-at cart-3 xray-room) (cart-at cart-4 gate-b5)
         (road transfer-belt xray-room) (road xray-room transfer-belt)
         (road xray-room gate-b2) (road gate-b2 xray-room)
         (road gate-b2 gate-b5) (road gate-b5 gate-b2)
         (parked-at af88 gate-b2) (parked-at kl12 gate-b5))
  (:goal (screened bag-4)))
