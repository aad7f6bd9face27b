; A valid typed domain for problem files whose header says "; domain: _typed_domain.pddl".
(define (domain typed-corpus)
  (:requirements :strips :typing)
  (:types surface robot - object
          block - surface)
  (:constants table - surface)
  (:predicates (on ?b - block ?s - surface)
               (holding ?r - robot ?b - block)
               (free ?r - robot))
  (:action pick
    :parameters (?r - robot ?b - block ?s - surface)
    :precondition (and (free ?r) (on ?b ?s))
    :effect (and (holding ?r ?b) (not (on ?b ?s)) (not (free ?r)))))
