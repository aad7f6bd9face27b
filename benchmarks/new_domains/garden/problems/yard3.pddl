; A loop of four spots: shed - bed1 - bed2 - pond - shed. Taps in the shed and at the pond.
; The robot holds the empty can1; three plants, plant1 and plant2 in bed1, plant3 in bed2.
(define (problem yard3)
  (:domain garden)
  (:instruction "Water all three plants.")
  (:objects shed bed1 bed2 pond - spot
            plant1 - flower
            plant2 plant3 - shrub
            can1 - can)
  (:init (bot-at shed)
         (path shed bed1) (path bed1 shed) (path bed1 bed2) (path bed2 bed1)
         (path bed2 pond) (path pond bed2) (path pond shed) (path shed pond)
         (tap-at shed) (tap-at pond)
         (grows-at plant1 bed1) (grows-at plant2 bed1) (grows-at plant3 bed2)
         (carrying-can can1))
  (:goal (and (watered plant1) (watered plant2) (watered plant3))))
