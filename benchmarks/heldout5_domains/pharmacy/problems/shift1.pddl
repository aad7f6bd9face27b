; Three pending scripts: rx1 needs amoxicillin (amx), rx2 ibuprofen (ibu), rx3 metformin (mtf);
; amx and ibu are on the shelf, mtf is still in delivery box bx1; fill bench fb, fridge frg,
; walk-up pickup window pkw and drive-thru window drv.
(define (problem shift1)
  (:domain pharmacy)
  (:instruction "Get rx3 filled.")
  (:objects rx1 rx2 rx3 - rx
            amx ibu mtf - drg
            bx1 - box
            fb frg pkw drv - loc)
  (:init (pnd rx1) (pnd rx2) (pnd rx3)
         (nds rx1 amx) (nds rx2 ibu) (nds rx3 mtf)
         (stk amx) (stk ibu) (inbx mtf bx1)
         (bnch fb) (wnd pkw) (wnd drv))
  (:goal (flld rx3)))
