; tandem clamped in s1: flat, lubed, brakes need adjusting.
; cargo on the rack: tyres ok, brakes ok, dry chain.
; fixie on the rack: all done, just not tagged yet. s2 clear, 1 spare tube (t1)
(define (problem bk2)
  (:domain bkshop)
  (:instruction "Adjust the tandem's brakes.")
  (:objects tandem cargo fixie - bike
            s1 s2 - stand
            t1 - tube)
  (:init (on-std tandem s1) (flt tandem) (lbd tandem)
         (at-rck cargo) (brk-ok cargo)
         (at-rck fixie) (lbd fixie) (brk-ok fixie)
         (std-clr s2)
         (tb-ok t1))
  (:goal (brk-ok tandem)))
