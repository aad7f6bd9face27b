; bmx: flat, dry chain, brakes off. mtb: tyres ok, dry chain, brakes ok.
; both on the rack, both stands clear, 2 spare tubes
(define (problem bk1)
  (:domain bkshop)
  (:instruction "Put the bmx on stand s1.")
  (:objects bmx mtb - bike
            s1 s2 - stand
            t1 t2 - tube)
  (:init (at-rck bmx) (at-rck mtb)
         (std-clr s1) (std-clr s2)
         (flt bmx) (brk-ok mtb)
         (tb-ok t1) (tb-ok t2))
  (:goal (on-std bmx s1)))
