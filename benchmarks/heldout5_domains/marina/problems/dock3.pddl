; Silver Fin is moored at berth A with a fouled hull; Night Owl is moored at berth B with a full
; tank; Red Kestrel sits covered on rack slot 1 with a low tank; slots 2 and 3 and the fuel berth
; are free; the crane is free.
(define (problem dock3)
  (:domain marina)
  (:instruction "Haul Silver Fin out of the water.")
  (:objects silver_fin night_owl red_kestrel - boat
            rack_1 rack_2 rack_3 - slot
            fuel_berth berth_a berth_b - berth)
  (:init (moored_at silver_fin berth_a) (hull_fouled silver_fin)
         (moored_at night_owl berth_b) (tank_full night_owl)
         (on_rack red_kestrel rack_1) (covered red_kestrel)
         (slot_empty rack_2) (slot_empty rack_3)
         (berth_free fuel_berth)
         (has_fuel_pump fuel_berth)
         (crane_free))
  (:goal (not (moored_at silver_fin berth_a))))
