; Three untagged, unscreened bags at the check-in hall; cart-1 waits at the x-ray room,
; cart-2 at the check-in hall. Flight ba204 is at stand-3, flight lh519 at stand-7.
(define (problem bags1)
  (:domain baggage-handling)
  (:instruction "Tag bag-1 for ba204.")
  (:objects bag-1 bag-2 bag-3 - bag
            cart-1 cart-2 - cart
            checkin-hall xray-room stand-3 stand-7 - place
            ba204 lh519 - flight)
  (:init (bag-at bag-1 checkin-hall) (bag-at bag-2 checkin-hall) (bag-at bag-3 checkin-hall)
         (untagged bag-1) (untagged bag-2) (untagged bag-3)
         (has-scanner xray-room)
         (cart-at cart-1 xray-room) (cart-at cart-2 checkin-hall)
         (road checkin-hall xray-room) (road xray-room checkin-hall)
         (road xray-room stand-3) (road stand-3 xray-room)
         (road xray-room stand-7) (road stand-7 xray-room)
         (parked-at ba204 stand-3) (parked-at lh519 stand-7))
  (:goal (tagged-for bag-1 ba204)))
