; Print shop. Printers take one paper stock at a time (load/unload); a queued doc is printed
; on the stock loaded in a printer and lands in that printer's output tray; the robot takes it
; from the tray to a location and may move it between locations; docs are bound at a location
; that has a binder.
(define (domain printshop)
  (:requirements :strips :typing :negative-preconditions)
  (:types doc prt stk loc)
  (:predicates
    (qd ?d - doc)
    (ld ?p - prt ?s - stk)
    (empty ?p - prt)
    (prtd ?d - doc ?s - stk)
    (in ?d - doc ?p - prt)
    (at ?d - doc ?l - loc)
    (bnd ?d - doc)
    (bdr ?l - loc))

  (:action load
    :parameters (?p - prt ?s - stk)
    :precondition (empty ?p)
    :effect (and (ld ?p ?s) (not (empty ?p))))

  (:action unload
    :parameters (?p - prt ?s - stk)
    :precondition (ld ?p ?s)
    :effect (and (empty ?p) (not (ld ?p ?s))))

  (:action print
    :parameters (?d - doc ?p - prt ?s - stk)
    :precondition (and (qd ?d) (ld ?p ?s))
    :effect (and (prtd ?d ?s) (in ?d ?p) (not (qd ?d))))

  (:action take
    :parameters (?d - doc ?p - prt ?l - loc)
    :precondition (in ?d ?p)
    :effect (and (at ?d ?l) (not (in ?d ?p))))

  (:action mv
    :parameters (?d - doc ?from - loc ?to - loc)
    :precondition (at ?d ?from)
    :effect (and (at ?d ?to) (not (at ?d ?from))))

  (:action bind
    :parameters (?d - doc ?l - loc)
    :precondition (and (at ?d ?l) (bdr ?l) (not (bnd ?d)))
    :effect (bnd ?d)))
