; expect: 8:44: :pose takes 3 numbers (x y z), got 4
; domain: _scene_domain.pddl
(define (problem p)
  (:domain scene-corpus)
  (:objects a b - block)
  (:scene
    (fixed table :box (1 1 0.04) :pose (0.4 0 -0.02))
    (movable a :box (0.05 0.05 0.05) :pose (0.4 0 0.025 0))
    (movable b :box (0.05 0.05 0.05) :pose (0.3 0.2 0.025)))
  (:goal (on a b)))
