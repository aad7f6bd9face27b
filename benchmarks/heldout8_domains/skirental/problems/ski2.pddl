; busy morning. bruno has the red carver, chloe has the kids boot. the blue carver and the
; kids ski are unwaxed, the powder ski is waxed; all three stand in the main rack.
; boot-38 and boot-44 are on the shelf.
(define (problem ski-2-morning)
  (:domain ski-rental)
  (:instruction "Give anna the powder ski.")
  (:objects anna bruno chloe - customer
            red-carver blue-carver kids-ski powder-ski - ski
            boot-38 boot-44 kids-boot - boot
            main-rack - rack)
  (:init (has-ski bruno red-carver) (waxed red-carver)
         (ski-on-rack blue-carver main-rack) (unwaxed blue-carver)
         (ski-on-rack kids-ski main-rack) (unwaxed kids-ski)
         (ski-on-rack powder-ski main-rack) (waxed powder-ski)
         (boot-on-shelf boot-38) (boot-on-shelf boot-44) (has-boot chloe kids-boot)
         (no-skis anna) (no-skis chloe)
         (no-boots anna) (no-boots bruno))
  (:goal (has-ski anna powder-ski)))
