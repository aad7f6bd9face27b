; Sea Breeze sits covered on rack slot 1 with a fouled hull; Blue Heron sits uncovered on slot 2,
; also fouled; Lucky Star is moored at berth A with a low tank; slots 3 and 4, berth B and the
; fuel berth are free; the crane is free.
(define (problem dock1)
  (:domain marina)
  (:instruction "Take the cover off Sea Breeze.")
  (:objects sea_breeze blue_heron lucky_star - boat
            rack_1 rack_2 rack_3 rack_4 - slot
            fuel_berth berth_a berth_b - berth)
  (:init (on_rack sea_breeze rack_1) (covered sea_breeze) (hull_fouled sea_breeze)
         (on_rack blue_heron rack_2) (hull_fouled blue_heron)
         (moored_at lucky_star berth_a)
         (slot_empty rack_3) (slot_empty rack_4)
         (berth_free fuel_berth) (berth_free berth_b)
         (has_fuel_pump fuel_berth)
         (crane_free))
  (:goal (not (covered sea_breeze))))
