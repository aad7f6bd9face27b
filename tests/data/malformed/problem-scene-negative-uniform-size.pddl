; expect: 9:33: sphere radius must be positive, got -0.01
; domain: _scene_domain.pddl
(define (problem p)
  (:domain scene-corpus)
  (:objects a b - block)
  (:scene
    (fixed table :box (1 1 0.04) :pose (0.4 0 -0.02))
    (movable a :box (0.05 0.05 0.05) :pose (0.4 0 0.025))
    (movable b :sphere (uniform -0.01 0.03) :pose (0.3 0.2 0.03)))
  (:goal (on a b)))
