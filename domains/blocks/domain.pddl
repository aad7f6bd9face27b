; Block stacking with a robot arm (seed 001: skills with preconditions and effects).
; Each skill is bound by name to a geometric implementation in skills/, each predicate
; to a classifier in predicates/. The :text templates are used in LLM prompts.
(define (domain blocks)
  (:requirements :strips :typing)
  (:types block)
  (:predicates
    (on ?a - block ?b - block) :text "{?a} is on top of {?b}"
    (ontable ?a - block)       :text "{?a} is on the table"
    (clear ?a - block)         :text "nothing is on top of {?a}"
    (handempty)                :text "the gripper is empty"
    (inhand ?a - block)        :text "the gripper holds {?a}")

  (:skill pick
    :parameters (?a - block)
    :text "pick up {?a} from the table"
    :precondition (and (clear ?a) (ontable ?a) (handempty))
    :effect (and (inhand ?a) (not (ontable ?a)) (not (clear ?a)) (not (handempty))))

  (:skill place
    :parameters (?a - block)
    :text "put {?a} down on the table"
    :precondition (inhand ?a)
    :effect (and (ontable ?a) (clear ?a) (handempty) (not (inhand ?a))))

  (:skill stack
    :parameters (?a - block ?b - block)
    :text "stack {?a} on top of {?b}"
    :precondition (and (inhand ?a) (clear ?b) (not (= ?a ?b)))
    :effect (and (on ?a ?b) (clear ?a) (handempty) (not (inhand ?a)) (not (clear ?b))))

  (:skill unstack
    :parameters (?a - block ?b - block)
    :text "take {?a} off {?b}"
    :precondition (and (on ?a ?b) (clear ?a) (handempty))
    :effect (and (inhand ?a) (clear ?b) (not (on ?a ?b)) (not (clear ?a)) (not (handempty)))))
