; A line: depot - main_line - siding_b, with grain_silo and freight_shed both off
; main_line and siding_a off siding_b. The locomotive is free at the depot.
; flat_car stands at the depot, hopper_1 at siding_a, box_wagon at the freight_shed
; with steel_beams already inside it; grain_sacks wait at the grain_silo.
(define (problem yard2)
  (:domain trainyard)
  (:instruction "Load the grain_sacks into hopper_1.")
  (:objects depot main_line siding_a siding_b grain_silo freight_shed - track
            flat_car hopper_1 box_wagon - wagon
            grain_sacks steel_beams - cargo)
  (:init (loco_at depot) (loco_free)
         (track_link depot main_line) (track_link main_line depot)
         (track_link main_line siding_b) (track_link siding_b main_line)
         (track_link main_line grain_silo) (track_link grain_silo main_line)
         (track_link main_line freight_shed) (track_link freight_shed main_line)
         (track_link siding_b siding_a) (track_link siding_a siding_b)
         (wagon_at flat_car depot) (wagon_at hopper_1 siding_a) (wagon_at box_wagon freight_shed)
         (cargo_in steel_beams box_wagon) (cargo_at grain_sacks grain_silo))
  (:goal (cargo_in grain_sacks hopper_1)))
