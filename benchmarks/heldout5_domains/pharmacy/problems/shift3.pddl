; rx1 (insulin) is filled, labelled and checked and waits in the fridge; rx2 needs atorvastatin
; (atv), still in box bx3; rx3 needs ibuprofen, in stock; rx4 (amx) was handed over earlier;
; omeprazole (omp) is in box bx4; fill bench, fridge, pickup window and drive-thru.
(define (problem shift3)
  (:domain pharmacy)
  (:instruction "Fill rx3.")
  (:objects rx1 rx2 rx3 rx4 - rx
            ins atv ibu amx omp - drg
            bx3 bx4 - box
            fb frg pkw drv - loc)
  (:init (flld rx1) (lbld rx1) (chkd rx1) (at rx1 frg)
         (pnd rx2) (pnd rx3)
         (flld rx4) (lbld rx4) (chkd rx4) (dlvd rx4)
         (nds rx1 ins) (nds rx2 atv) (nds rx3 ibu) (nds rx4 amx)
         (stk ibu) (stk amx) (inbx atv bx3) (inbx omp bx4)
         (bnch fb) (wnd pkw) (wnd drv))
  (:goal (flld rx3)))
