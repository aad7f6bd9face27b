; Hospital delivery robot: drives between linked wards and halls, loads supplies onto
; carts and unloads them, and pushes carts from ward to ward. Pushing a cart drains the
; battery, so the robot must plug in at a charger before each push.
(define (domain hospital)
  (:requirements :strips :typing :negative-preconditions)
  (:types ward cart supply)
  (:predicates
    (robot-at ?w - ward)
    (is-linked ?w1 - ward ?w2 - ward)
    (cart-at ?c - cart ?w - ward)
    (supply-at ?s - supply ?w - ward)
    (supply-on ?s - supply ?c - cart)
    (is-charged)
    (has-charger ?w - ward)
    (is-urgent ?s - supply))

  (:skill move-to
    :parameters (?from - ward ?to - ward)
    :precondition (and (robot-at ?from) (is-linked ?from ?to))
    :effect (and (robot-at ?to) (not (robot-at ?from))))

  (:skill push-cart
    :parameters (?c - cart ?from - ward ?to - ward)
    :precondition (and (robot-at ?from) (cart-at ?c ?from) (is-linked ?from ?to) (is-charged))
    :effect (and (robot-at ?to) (cart-at ?c ?to)
                 (not (robot-at ?from)) (not (cart-at ?c ?from)) (not (is-charged))))

  (:skill plug-in
    :parameters (?w - ward)
    :precondition (and (robot-at ?w) (has-charger ?w) (not (is-charged)))
    :effect (is-charged))

  (:skill load-onto
    :parameters (?s - supply ?c - cart ?w - ward)
    :precondition (and (robot-at ?w) (cart-at ?c ?w) (supply-at ?s ?w))
    :effect (and (supply-on ?s ?c) (not (supply-at ?s ?w))))

  (:skill unload-from
    :parameters (?s - supply ?c - cart ?w - ward)
    :precondition (and (robot-at ?w) (cart-at ?c ?w) (supply-on ?s ?c))
    :effect (and (supply-at ?s ?w) (not (supply-on ?s ?c)))))
