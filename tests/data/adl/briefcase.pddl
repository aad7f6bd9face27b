; ADL briefcase world: conditional and universal effects, negative and disjunctive
; preconditions, existential and universal goals, equality, constants.
(define (domain briefcase)
  (:requirements :adl)
  (:types location portable - object item - portable)
  (:constants bag - object)
  (:predicates (at-bag ?l - location) (at ?p - portable ?l - location)
               (in ?p - portable) (locked))
  (:action move
    :parameters (?from ?to - location)
    :precondition (and (at-bag ?from) (not (= ?from ?to)) (not (locked)))
    :effect (and (at-bag ?to) (not (at-bag ?from))
                 (forall (?p - portable)
                   (when (in ?p) (and (at ?p ?to) (not (at ?p ?from)))))))
  (:action put-in
    :parameters (?p - portable ?l - location)
    :precondition (and (at ?p ?l) (at-bag ?l) (not (in ?p)))
    :effect (in ?p))
  (:action take-out
    :parameters (?p - portable)
    :precondition (in ?p)
    :effect (not (in ?p)))
  (:action toggle-lock
    :parameters ()
    :precondition (or (locked) (forall (?p - portable) (imply (in ?p) (exists (?l - location) (and (at ?p ?l) (at-bag ?l))))))
    :effect (and (when (locked) (not (locked))) (when (not (locked)) (locked)))))
