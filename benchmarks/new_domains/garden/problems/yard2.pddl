; shed (tap) joined to bed1, bed2 and bed3. can1 is full and stands in bed1; can2 is empty in the shed.
; plant2 was watered already. The robot starts in bed2.
(define (problem yard2)
  (:domain garden)
  (:instruction "Water plant1 and plant3.")
  (:objects shed bed1 bed2 bed3 - spot
            plant1 plant3 - flower
            plant2 - shrub
            can1 can2 - can)
  (:init (bot-at bed2)
         (path shed bed1) (path bed1 shed) (path shed bed2) (path bed2 shed)
         (path shed bed3) (path bed3 shed)
         (tap-at shed)
         (grows-at plant1 bed1) (grows-at plant2 bed2) (grows-at plant3 bed3)
         (watered plant2)
         (can-at can1 bed1) (can-full can1)
         (can-at can2 shed))
  (:goal (and (watered plant1) (watered plant3))))
