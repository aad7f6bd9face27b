; rx4 (amx) is filled and labelled on the fill bench but not checked; rx5 needs insulin (ins), in
; stock; rx6 needs lisinopril (lsn), still in box bx2; rx7 needs amx; one pickup window pkw.
(define (problem shift2)
  (:domain pharmacy)
  (:instruction "Fill rx5.")
  (:objects rx4 rx5 rx6 rx7 - rx
            amx ins lsn - drg
            bx2 - box
            fb frg pkw - loc)
  (:init (flld rx4) (lbld rx4) (at rx4 fb)
         (pnd rx5) (pnd rx6) (pnd rx7)
         (nds rx4 amx) (nds rx5 ins) (nds rx6 lsn) (nds rx7 amx)
         (stk amx) (stk ins) (inbx lsn bx2)
         (bnch fb) (wnd pkw))
  (:goal (flld rx5)))
