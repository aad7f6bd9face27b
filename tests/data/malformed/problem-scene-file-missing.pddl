; expect: 6:16: cannot read scene file no-such-file.scene
; domain: _scene_domain.pddl
(define (problem p)
  (:domain scene-corpus)
  (:objects a b - block)
  (:scene-file "no-such-file.scene")
  (:goal (on a b)))
