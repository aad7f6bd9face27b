; shed (tap) - bed1 - bed2. One empty can in the shed; plant1 (a flower) in bed1, plant2 (a shrub) in bed2.
(define (problem yard1)
  (:domain garden)
  (:instruction "Water plant1.")
  (:objects shed bed1 bed2 - spot
            plant1 - flower
            plant2 - shrub
            can1 - can)
  (:init (bot-at shed)
         (path shed bed1) (path bed1 shed) (path bed1 bed2) (path bed2 bed1)
         (tap-at shed)
         (grows-at plant1 bed1) (grows-at plant2 bed2)
         (can-at can1 shed))
  (:goal (watered plant1)))
