; roadie in s1: flat, otherwise lubed + brakes ok.
; kids bike on the rack: flat, dry chain, brakes off.
; ebike on the rack, serviced and already tagged ready. s2 clear, spares t1 t2
(define (problem bk3)
  (:domain bkshop)
  (:instruction "Fix the flat on the roadie with tube t1.")
  (:objects roadie kids ebike - bike
            s1 s2 - stand
            t1 t2 - tube)
  (:init (on-std roadie s1) (flt roadie) (lbd roadie) (brk-ok roadie)
         (at-rck kids) (flt kids)
         (at-rck ebike) (lbd ebike) (brk-ok ebike) (rdy ebike)
         (std-clr s2)
         (tb-ok t1) (tb-ok t2))
  (:goal (and (not (flt roadie)) (not (tb-ok t1)))))
