; Late check-in: bag7 (untagged) and bag8 (tagged for ua901) at the check-in hall; bag9 was
; screened and tagged for ua901 but got left at the stand of dl33. One cart, cart-5, at the
; check-in hall. ua901 at stand-1, dl33 at stand-2. The scanner is in the screening hall.
(define (problem bags3)
  (:domain baggage-handling)
  (:instruction "Put bag9 onto cart-5.")
  (:objects bag7 bag8 bag9 - bag
            cart-5 - cart
            checkin-hall screening-hall stand-1 stand-2 - place
            ua901 dl33 - flight)
  (:init (bag-at bag7 checkin-hall) (bag-at bag8 checkin-hall) (bag-at bag9 stand-2)
         (untagged bag7) (tagged-for bag8 ua901) (tagged-for bag9 ua901) (screened bag9)
         (has-scanner screening-hall)
         (cart-at cart-5 checkin-hall)
         (road checkin-hall screening-hall) (road screening-hall checkin-hall)
         (road screening-hall stand-1) (road stand-1 screening-hall)
         (road screening-hall stand-2) (road stand-2 screening-hall)
         (road stand-1 stand-2) (road stand-2 stand-1)
         (parked-at ua901 stand-1) (parked-at dl33 stand-2))
  (:goal (in-cart bag9 cart-5)))
