; Mail robot: collects letters into its bag, stamps them at a stamp desk, and delivers each
; letter to the office it is addressed to (or just drops a letter off somewhere).
(define (domain mail)
  (:requirements :strips :typing :negative-preconditions)
  (:types office letter)
  (:predicates
    (bot-loc ?o - office)
    (hall ?o1 - office ?o2 - office)
    (letter-at ?l - letter ?o - office)
    (in-bag ?l - letter)
    (addressed-to ?l - letter ?o - office)
    (stamp-desk ?o - office)
    (stamped ?l - letter)
    (delivered ?l - letter))

  (:action move
    :parameters (?from - office ?to - office)
    :precondition (and (bot-loc ?from) (hall ?from ?to))
    :effect (and (bot-loc ?to) (not (bot-loc ?from))))

  (:action collect
    :parameters (?l - letter ?o - office)
    :precondition (and (bot-loc ?o) (letter-at ?l ?o) (not (delivered ?l)))
    :effect (and (in-bag ?l) (not (letter-at ?l ?o))))

  (:action stamp-letter
    :parameters (?l - letter ?o - office)
    :precondition (and (bot-loc ?o) (stamp-desk ?o) (in-bag ?l) (not (stamped ?l)))
    :effect (stamped ?l))

  (:action deliver
    :parameters (?l - letter ?o - office)
    :precondition (and (bot-loc ?o) (in-bag ?l) (addressed-to ?l ?o) (stamped ?l))
    :effect (and (delivered ?l) (letter-at ?l ?o) (not (in-bag ?l))))

  (:action drop-letter
    :parameters (?l - letter ?o - office)
    :precondition (and (bot-loc ?o) (in-bag ?l))
    :effect (and (letter-at ?l ?o) (not (in-bag ?l)))))
