; Library robot. Carts move between shelves and desks; a book is loaded onto a cart at the
; cart's location and unloaded there. At a desk, a damaged book can be repaired and an
; undamaged book lent to the patron at that desk; a lent book is returned at its patron's desk.
(define (domain library)
  (:requirements :strips :typing :negative-preconditions)
  (:types loc book cart patron - object
          shelf desk - loc)
  (:predicates
    (cart-at ?c - cart ?l - loc)
    (on ?b - book ?l - loc)
    (in ?b - book ?c - cart)
    (lent ?b - book ?p - patron)
    (pat-at ?p - patron ?d - desk)
    (dmg ?b - book))

  (:action move-cart
    :parameters (?c - cart ?from - loc ?to - loc)
    :precondition (cart-at ?c ?from)
    :effect (and (cart-at ?c ?to) (not (cart-at ?c ?from))))

  (:action load
    :parameters (?b - book ?c - cart ?l - loc)
    :precondition (and (on ?b ?l) (cart-at ?c ?l))
    :effect (and (in ?b ?c) (not (on ?b ?l))))

  (:action unload
    :parameters (?b - book ?c - cart ?l - loc)
    :precondition (and (in ?b ?c) (cart-at ?c ?l))
    :effect (and (on ?b ?l) (not (in ?b ?c))))

  (:action repair
    :parameters (?b - book ?d - desk)
    :precondition (and (on ?b ?d) (dmg ?b))
    :effect (not (dmg ?b)))

  (:action lend
    :parameters (?b - book ?p - patron ?d - desk)
    :precondition (and (on ?b ?d) (pat-at ?p ?d) (not (dmg ?b)))
    :effect (and (lent ?b ?p) (not (on ?b ?d))))

  (:action return
    :parameters (?b - book ?p - patron ?d - desk)
    :precondition (and (lent ?b ?p) (pat-at ?p ?d))
    :effect (and (on ?b ?d) (not (lent ?b ?p)))))
