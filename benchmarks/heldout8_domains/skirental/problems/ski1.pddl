; opening time. ski-1 (waxed) and ski-2 (unwaxed) in the front rack, ski-3 (waxed) in the
; back rack, both boots on the shelf. anna and bruno have rented nothing yet.
(define (problem ski-1-opening)
  (:domain ski-rental)
  (:instruction "Rent ski-1 to anna.")
  (:objects anna bruno - customer
            ski-1 ski-2 ski-3 - ski
            boot-38 boot-43 - boot
            front-rack back-rack - rack)
  (:init (ski-on-rack ski-1 front-rack) (ski-on-rack ski-2 front-rack)
         (ski-on-rack ski-3 back-rack)
         (waxed ski-1) (unwaxed ski-2) (waxed ski-3)
         (boot-on-shelf boot-38) (boot-on-shelf boot-43)
         (no-skis anna) (no-skis bruno) (no-boots anna) (no-boots bruno))
  (:goal (has-ski anna ski-1)))
