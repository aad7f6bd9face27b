; portraRoll is developed and hanging; delta100 sits developed in tankA;
; fomaRoll is still in its canister; tankB empty. safelight on, room light off.
; three sheets in the box.
(define (problem dark2)
  (:domain darkRoom)
  (:instruction "Hang up delta100.")
  (:objects portraRoll delta100 fomaRoll - film
            tankA tankB - tank
            sheetA sheetB sheetC - paper)
  (:init (isOn safeLight)
         (hanging portraRoll) (developed portraRoll)
         (inTank delta100 tankA) (developed delta100)
         (inCanister fomaRoll) (tankEmpty tankB)
         (inBox sheetA) (inBox sheetB) (inBox sheetC))
  (:goal (hanging delta100)))
