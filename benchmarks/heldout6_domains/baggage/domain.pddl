; Airport baggage handling. Bags get a destination tag, are screened at a place with an
; x-ray scanner, are loaded onto baggage carts, driven along the service roads and stowed in
; the hold of the flight they are tagged for, when the cart is at that aircraft's stand.
(define (domain baggage-handling)
  (:requirements :strips :typing :negative-preconditions)
  (:types bag cart place flight)
  (:predicates
    (bag-at ?b - bag ?p - place)
    (untagged ?b - bag)
    (tagged-for ?b - bag ?f - flight)
    (screened ?b - bag)
    (has-scanner ?p - place)
    (in-cart ?b - bag ?c - cart)
    (cart-at ?c - cart ?p - place)
    (road ?from - place ?to - place)
    (parked-at ?f - flight ?p - place)
    (in-hold ?b - bag ?f - flight))

  (:action tag-bag
    :parameters (?b - bag ?f - flight ?p - place)
    :precondition (and (bag-at ?b ?p) (untagged ?b))
    :effect (and (tagged-for ?b ?f) (not (untagged ?b))))

  (:action screen-bag
    :parameters (?b - bag ?p - place)
    :precondition (and (bag-at ?b ?p) (has-scanner ?p) (not (screened ?b)))
    :effect (screened ?b))

  (:action load-cart
    :parameters (?b - bag ?c - cart ?p - place)
    :precondition (and (bag-at ?b ?p) (cart-at ?c ?p))
    :effect (and (in-cart ?b ?c) (not (bag-at ?b ?p))))

  (:action unload-cart
    :parameters (?b - bag ?c - cart ?p - place)
    :precondition (and (in-cart ?b ?c) (cart-at ?c ?p))
    :effect (and (bag-at ?b ?p) (not (in-cart ?b ?c))))

  (:action drive-cart
    :parameters (?c - cart ?from - place ?to - place)
    :precondition (and (cart-at ?c ?from) (road ?from ?to))
    :effect (and (cart-at ?c ?to) (not (cart-at ?c ?from))))

  (:action stow-bag
    :parameters (?b - bag ?c - cart ?f - flight ?p - place)
    :precondition (and (in-cart ?b ?c) (cart-at ?c ?p) (parked-at ?f ?p)
                       (tagged-for ?b ?f) (screened ?b))
    :effect (and (in-hold ?b ?f) (not (in-cart ?b ?c)))))
