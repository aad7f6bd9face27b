; A valid typed domain with geometric predicates for the scene corpus files: problem files
; whose header says "; domain: _scene_domain.pddl". Every used predicate has a classifier
; in predicates/; (in ?a ?r) has none, is used nowhere, and makes regions need no body.
(define (domain scene-corpus)
  (:requirements :strips :typing)
  (:types block region - object)
  (:constants table - object)
  (:predicates (on ?a - block ?b - block) (ontable ?a - block) (clear ?a - block)
               (handempty) (inhand ?a - block) (in ?a - block ?r - region))
  (:action pick
    :parameters (?a - block)
    :precondition (and (clear ?a) (ontable ?a) (handempty))
    :effect (and (inhand ?a) (not (ontable ?a)) (not (clear ?a)) (not (handempty))))
  (:action stack
    :parameters (?a - block ?b - block)
    :precondition (and (inhand ?a) (clear ?b))
    :effect (and (on ?a ?b) (clear ?a) (handempty) (not (inhand ?a)) (not (clear ?b)))))
