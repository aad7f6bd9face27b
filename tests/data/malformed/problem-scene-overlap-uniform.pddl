; expect: 10:14: body b overlaps body crate in all 100 samples for seed 0: the pose of b is inside crate
; domain: _scene_domain.pddl
(define (problem p)
  (:domain scene-corpus)
  (:objects a b - block crate - region)
  (:scene
    (fixed table :box (1 1 0.04) :pose (0.4 0 -0.02))
    (fixed crate :box (0.3 0.3 0.2) :pose (0.3 0.2 0.1))
    (movable a :box (0.05 0.05 0.05) :pose (0.6 0 0.025))
    (movable b :box (0.05 0.05 0.05) :pose ((uniform 0.25 0.35) (uniform 0.15 0.25) 0.1)))
  (:goal (on a b)))
