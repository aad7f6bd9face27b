; depot - west_junction - east_junction in a row; coal_yard off west_junction,
; freight_shed off east_junction. The locomotive is at the depot with tank_car hitched.
; hopper_1 and hopper_2 stand in the coal_yard with coal_load; oil_drums are at the
; depot; timber_stack is inside hopper_2.
(define (problem yard3)
  (:domain trainyard)
  (:instruction "Unhitch the tank_car.")
  (:objects depot west_junction east_junction coal_yard freight_shed - track
            hopper_1 hopper_2 tank_car - wagon
            coal_load oil_drums timber_stack - cargo)
  (:init (loco_at depot) (hitched tank_car)
         (track_link depot west_junction) (track_link west_junction depot)
         (track_link west_junction east_junction) (track_link east_junction west_junction)
         (track_link west_junction coal_yard) (track_link coal_yard west_junction)
         (track_link east_junction freight_shed) (track_link freight_shed east_junction)
         (wagon_at tank_car depot) (wagon_at hopper_1 coal_yard) (wagon_at hopper_2 coal_yard)
         (cargo_at coal_load coal_yard) (cargo_at oil_drums depot)
         (cargo_in timber_stack hopper_2))
  (:goal (loco_free)))
