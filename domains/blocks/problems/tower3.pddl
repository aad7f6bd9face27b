; Three 5 cm cubes on a table in front of the Panda; build red on green on blue.
; No :init: the symbolic state is computed from the scene by the predicate classifiers.
(define (problem tower3)
  (:domain blocks)
  (:instruction "Build a tower: blue at the bottom, then green, with red on top.")
  (:objects red green blue - block)
  (:scene
    (robot panda :base (0 0 0))
    (fixed table :box (1.2 1.4 0.04) :pose (0.35 0 -0.02) :color (0.82 0.71 0.55 1))
    (movable red   :box (0.05 0.05 0.05) :pose ((uniform 0.40 0.50) (uniform 0.15 0.25) 0.025) :yaw (uniform -0.4 0.4) :color red)
    (movable green :box (0.05 0.05 0.05) :pose ((uniform 0.45 0.55) (uniform -0.05 0.05) 0.025) :yaw (uniform -0.4 0.4) :color green)
    (movable blue  :box (0.05 0.05 0.05) :pose ((uniform 0.40 0.50) (uniform -0.25 -0.15) 0.025) :yaw (uniform -0.4 0.4) :color blue))
  (:goal (and (on red green) (on green blue))))
