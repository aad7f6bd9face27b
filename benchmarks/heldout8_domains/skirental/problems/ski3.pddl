; afternoon. dana has ski-1 and boot-1. ski-2 (unwaxed) in the north rack, ski-3 (unwaxed)
; and ski-4 (waxed) in the south rack. boot-2 and boot-3 on the shelf. emil has nothing.
(define (problem ski-3-afternoon)
  (:domain ski-rental)
  (:instruction "Rent ski-4 and boot-2 to emil.")
  (:objects dana emil - customer
            ski-1 ski-2 ski-3 ski-4 - ski
            boot-1 boot-2 boot-3 - boot
            rack-north rack-south - rack)
  (:init (has-ski dana ski-1) (waxed ski-1) (has-boot dana boot-1)
         (ski-on-rack ski-2 rack-north) (unwaxed ski-2)
         (ski-on-rack ski-3 rack-south) (unwaxed ski-3)
         (ski-on-rack ski-4 rack-south) (waxed ski-4)
         (boot-on-shelf boot-2) (boot-on-shelf boot-3)
         (no-skis emil) (no-boots emil))
  (:goal (and (has-ski emil ski-4) (has-boot emil boot-2))))
