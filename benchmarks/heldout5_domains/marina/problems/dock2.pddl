; The crane is holding Wave Dancer (uncovered, low tank); Salty Dog sits covered on rack slot 1;
; Morning Mist is moored at the fuel berth with a full tank; slots 2 and 3 and berth A are free.
(define (problem dock2)
  (:domain marina)
  (:instruction "Put Wave Dancer on rack slot 3.")
  (:objects wave_dancer salty_dog morning_mist - boat
            rack_1 rack_2 rack_3 - slot
            fuel_berth berth_a - berth)
  (:init (crane_holding wave_dancer)
         (on_rack salty_dog rack_1) (covered salty_dog)
         (moored_at morning_mist fuel_berth) (tank_full morning_mist)
         (slot_empty rack_2) (slot_empty rack_3)
         (berth_free berth_a)
         (has_fuel_pump fuel_berth))
  (:goal (on_rack wave_dancer rack_3)))
