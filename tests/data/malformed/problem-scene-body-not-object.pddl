; expect: 10:14: movable scene body ghost is not an object of the problem or a constant of domain scene-corpus
; domain: _scene_domain.pddl
(define (problem p)
  (:domain scene-corpus)
  (:objects a b - block)
  (:scene
    (fixed table :box (1 1 0.04) :pose (0.4 0 -0.02))
    (movable a :box (0.05 0.05 0.05) :pose (0.4 0 0.025))
    (movable b :box (0.05 0.05 0.05) :pose (0.3 0.2 0.025))
    (movable ghost :box (0.05 0.05 0.05) :pose (0.3 -0.2 0.025)))
  (:goal (on a b)))
