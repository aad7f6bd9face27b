; The robot is carrying a newspaper; a magazine and a tin can lie on the floor and a wine
; bottle is already in the green bin. Only the blue (paper) bin is open.
(define (problem sort3)
  (:domain recycling)
  (:instruction "Put the tin can in the yellow bin.")
  (:objects newspaper magazine tin-can wine-bottle - item
            green-bin blue-bin yellow-bin - bin)
  (:init (carrying newspaper)
         (on-floor magazine) (on-floor tin-can)
         (in-bin wine-bottle green-bin)
         (lid-open blue-bin)
         (takes blue-bin newspaper) (takes blue-bin magazine)
         (takes green-bin wine-bottle) (takes yellow-bin tin-can))
  (:goal (in-bin tin-can yellow-bin)))
