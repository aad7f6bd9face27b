; 4 cubes on a table in front of the Panda. No :init: the classifiers compute it from the scene.
(define (problem tower4)
  (:domain blocks)
  (:instruction "Stack all four blocks into one tower: yellow at the bottom, then blue, then green, with red on top.")
  (:objects red green blue yellow - block)
  (:scene
    (robot panda :base (0 0 0))
    (fixed table :box (1.2 1.4 0.04) :pose (0.35 0 -0.02) :color (0.82 0.71 0.55 1))
    (movable red     :box (0.05 0.05 0.05) :pose ((uniform 0.37 0.43) (uniform 0.19 0.25) 0.025) :yaw (uniform -0.4 0.4) :color red)
    (movable green   :box (0.05 0.05 0.05) :pose ((uniform 0.47 0.53) (uniform -0.03 0.03) 0.025) :yaw (uniform -0.4 0.4) :color green)
    (movable blue    :box (0.05 0.05 0.05) :pose ((uniform 0.37 0.43) (uniform -0.25 -0.19) 0.025) :yaw (uniform -0.4 0.4) :color blue)
    (movable yellow  :box (0.05 0.05 0.05) :pose ((uniform 0.55 0.61) (uniform 0.13 0.19) 0.025) :yaw (uniform -0.4 0.4) :color yellow)
  )
  (:goal (and (on red green) (on green blue) (on blue yellow))))
