; Start of the night: both telescopes have their covers on and point at Polaris, both
; cameras are in the cabinet and both camera ports are free. Nothing has been imaged yet.
(define (problem obs1)
  (:domain observatory)
  (:instruction "Take the dust cover off the big reflector.")
  (:objects big_reflector small_refractor - telescope
            mono_ccd color_camera - camera
            polaris andromeda_galaxy orion_nebula jupiter - sky_target)
  (:init (covered big_reflector) (covered small_refractor)
         (port_free big_reflector) (port_free small_refractor)
         (camera_stowed mono_ccd) (camera_stowed color_camera)
         (aimed_at big_reflector polaris) (aimed_at small_refractor polaris))
  (:goal (uncovered big_reflector)))
