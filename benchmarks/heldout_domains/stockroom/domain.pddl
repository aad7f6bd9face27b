; Stockroom robot: drives between the dock and the shelves of a small warehouse aisle,
; picks up one package (a box or a tub) at a time and puts it down at its location.
(define (domain stockroom)
  (:requirements :strips :typing)
  (:types loc pkg - object
          box tub - pkg)
  (:predicates
    (at ?l - loc)
    (adj ?a - loc ?b - loc)
    (on ?p - pkg ?l - loc)
    (hold ?p - pkg)
    (free))

  (:skill move
    :parameters (?a - loc ?b - loc)
    :precondition (and (at ?a) (adj ?a ?b))
    :effect (and (at ?b) (not (at ?a))))

  (:skill pick
    :parameters (?p - pkg ?l - loc)
    :precondition (and (at ?l) (on ?p ?l) (free))
    :effect (and (hold ?p) (not (on ?p ?l)) (not (free))))

  (:skill drop
    :parameters (?p - pkg ?l - loc)
    :precondition (and (at ?l) (hold ?p))
    :effect (and (on ?p ?l) (free) (not (hold ?p)))))
