; Mid-session: scope_1 is uncovered, carries cam_a and points at the moon, which has been
; imaged; scope_2 is covered, points at saturn and its port is free; scope_3 is uncovered,
; points at the pleiades and its port is free; cam_b is in the cabinet.
(define (problem obs2)
  (:domain observatory)
  (:instruction "Take a picture of the pleiades.")
  (:objects scope_1 scope_2 scope_3 - telescope
            cam_a cam_b - camera
            moon saturn pleiades crab_nebula - sky_target)
  (:init (uncovered scope_1) (covered scope_2) (uncovered scope_3)
         (camera_on cam_a scope_1) (camera_stowed cam_b)
         (port_free scope_2) (port_free scope_3)
         (aimed_at scope_1 moon) (aimed_at scope_2 saturn) (aimed_at scope_3 pleiades)
         (photographed moon))
  (:goal (photographed pleiades)))
