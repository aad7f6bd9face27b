; both lights on. ektarRoll loaded in the only tank, not developed yet.
; kodakGold still in its canister.
; oldNeg hangs on the line; print1 was exposed from it but not developed yet; print2 in the box.
(define (problem dark3)
  (:domain darkRoom)
  (:instruction "Develop ektarRoll.")
  (:objects ektarRoll kodakGold oldNeg - film
            devTank - tank
            print1 print2 - paper)
  (:init (isOn roomLight) (isOn safeLight)
         (inTank ektarRoll devTank) (inCanister kodakGold)
         (hanging oldNeg) (developed oldNeg)
         (exposedFrom print1 oldNeg) (inBox print2))
  (:goal (developed ektarRoll)))
