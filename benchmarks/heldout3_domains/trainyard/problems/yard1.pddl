; main_line links siding_a, freight_shed and coal_yard (a star). The locomotive is free
; on siding_a next to box_wagon; hopper_1 and coal_load are in the coal_yard,
; timber_stack waits at the freight_shed.
(define (problem yard1)
  (:domain trainyard)
  (:instruction "Hitch the box_wagon.")
  (:objects main_line siding_a freight_shed coal_yard - track
            box_wagon hopper_1 - wagon
            coal_load timber_stack - cargo)
  (:init (loco_at siding_a) (loco_free)
         (track_link siding_a main_line) (track_link main_line siding_a)
         (track_link main_line freight_shed) (track_link freight_shed main_line)
         (track_link main_line coal_yard) (track_link coal_yard main_line)
         (wagon_at box_wagon siding_a) (wagon_at hopper_1 coal_yard)
         (cargo_at coal_load coal_yard) (cargo_at timber_stack freight_shed))
  (:goal (hitched box_wagon)))
