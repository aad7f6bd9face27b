; A small domain written as a new user would: IPC style, no :text templates.
(define (domain courier)
  (:requirements :strips :typing)
  (:types room parcel)
  (:predicates (robot-at ?r - room) (parcel-at ?p - parcel ?r - room) (holding ?p - parcel) (hand-free)
               (linked ?a - room ?b - room))
  (:action walk
    :parameters (?from - room ?to - room)
    :precondition (and (robot-at ?from) (linked ?from ?to))
    :effect (and (robot-at ?to) (not (robot-at ?from))))
  (:action grab
    :parameters (?p - parcel ?r - room)
    :precondition (and (parcel-at ?p ?r) (robot-at ?r) (hand-free))
    :effect (and (holding ?p) (not (parcel-at ?p ?r)) (not (hand-free))))
  (:action drop
    :parameters (?p - parcel ?r - room)
    :precondition (and (holding ?p) (robot-at ?r))
    :effect (and (parcel-at ?p ?r) (hand-free) (not (holding ?p)))))
