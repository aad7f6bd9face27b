; expect: 8:3: a problem has either (:scene ...) or (:scene-file ...), not both
; domain: _scene_domain.pddl
(define (problem p)
  (:domain scene-corpus)
  (:objects a b - block)
  (:scene (movable a :box (0.05 0.05 0.05) :pose (0.4 0 0.025))
          (movable b :box (0.05 0.05 0.05) :pose (0.3 0.2 0.025)))
  (:scene-file "blocks.scene")
  (:goal (on a b)))
