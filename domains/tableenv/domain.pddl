; TableEnv (Text2Motion, seed 000): a Panda, a table, a rack, boxes and an L-shaped hook.
; Reachability is deliberately not symbolic: pick has no "in reach" precondition, so the
; planner only learns that a box is out of reach when geometric verification of (pick box)
; fails, and must then find the hook plan. Pull therefore changes no symbolic fact.
; Skills bind by name to skills/ (pick, place, pull, push); predicates to predicates/.
(define (domain tableenv)
  (:requirements :strips :typing :negative-preconditions :existential-preconditions
                 :universal-preconditions :conditional-effects)
  (:types movable surface - object
          box hook - movable
          rack - surface)
  (:constants table - surface rack - rack)
  (:predicates
    (on ?a - movable ?s - surface) :text "{?a} is on {?s}"
    (inhand ?a - movable)          :text "the robot holds {?a}"
    (handempty)                    :text "the gripper is empty"
    (under ?a - box ?r - rack)     :text "{?a} is under {?r}")

  (:skill pick
    :parameters (?a - movable)
    :text "pick({?a})"
    :precondition (and (handempty) (not (exists (?r - rack) (under ?a ?r))))
    :effect (and (inhand ?a) (not (handempty)) (forall (?s - surface) (not (on ?a ?s)))))

  (:skill place
    :parameters (?a - movable ?s - surface)
    :text "place({?a}, {?s})"
    :precondition (inhand ?a)
    :effect (and (on ?a ?s) (handempty) (not (inhand ?a))))

  (:skill pull
    :parameters (?a - box ?h - hook)
    :text "pull({?a}, {?h})"
    :precondition (and (inhand ?h) (on ?a table))
    :effect (and))

  (:skill push
    :parameters (?a - box ?h - hook ?r - rack)
    :text "push({?a}, {?h}, {?r})"
    :precondition (and (inhand ?h) (on ?a table) (not (under ?a ?r)))
    :effect (under ?a ?r)))
