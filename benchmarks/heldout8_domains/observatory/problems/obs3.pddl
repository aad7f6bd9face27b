; The main reflector is covered, points at venus and has a free port; the guide scope is
; uncovered, points at sirius and carries the webcam. The mono CCD and the DSLR are in the
; cabinet. Venus has already been imaged.
(define (problem obs3)
  (:domain observatory)
  (:instruction "Photograph mars and the ring nebula.")
  (:objects main_reflector guide_scope - telescope
            mono_ccd dslr webcam - camera
            mars venus sirius whirlpool_galaxy ring_nebula - sky_target)
  (:init (covered main_reflector) (uncovered guide_scope)
         (port_free main_reflector) (camera_on webcam guide_scope)
         (camera_stowed mono_ccd) (camera_stowed dslr)
         (aimed_at main_reflector venus) (aimed_at guide_scope sirius)
         (photographed venus))
  (:goal (and (photographed mars) (photographed ring_nebula))))
