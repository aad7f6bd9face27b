; two undeveloped rolls still in their canisters, both tanks empty,
; room light on, safelight off, two sheets of paper in the box
(define (problem dark1)
  (:domain darkRoom)
  (:instruction "Switch the room light off.")
  (:objects hp5Roll triXRoll - film
            tankA tankB - tank
            sheet1 sheet2 - paper)
  (:init (isOn roomLight)
         (inCanister hp5Roll) (inCanister triXRoll)
         (tankEmpty tankA) (tankEmpty tankB)
         (inBox sheet1) (inBox sheet2))
  (:goal (not (isOn roomLight))))
