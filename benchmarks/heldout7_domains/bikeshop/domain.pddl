; bike repair shop
;   at-rck  = bike is on the customer rack     on-std = bike clamped in a repair stand
;   std-clr = stand has nothing in it          flt    = tyre is flat
;   tb-ok   = spare inner tube still in stock  lbd    = chain lubed
;   brk-ok  = brakes adjusted                  rdy    = tagged ready for pickup
; work (fix a flat w/ a spare tube, lube, brakes) only on a stand.
; a bike is tagged ready on the rack, once it has no flat, is lubed and has good brakes.
(define (domain bkshop)
  (:requirements :strips :typing :negative-preconditions)
  (:types bike stand tube)
  (:predicates
    (at-rck ?b - bike)
    (on-std ?b - bike ?s - stand)
    (std-clr ?s - stand)
    (flt ?b - bike)
    (tb-ok ?t - tube)
    (lbd ?b - bike)
    (brk-ok ?b - bike)
    (rdy ?b - bike))

  (:action mnt
    :parameters (?b - bike ?s - stand)
    :precondition (and (at-rck ?b) (std-clr ?s))
    :effect (and (on-std ?b ?s) (not (at-rck ?b)) (not (std-clr ?s))))

  (:action dsmnt
    :parameters (?b - bike ?s - stand)
    :precondition (on-std ?b ?s)
    :effect (and (at-rck ?b) (std-clr ?s) (not (on-std ?b ?s))))

  (:action fix-flt
    :parameters (?b - bike ?s - stand ?t - tube)
    :precondition (and (on-std ?b ?s) (flt ?b) (tb-ok ?t))
    :effect (and (not (flt ?b)) (not (tb-ok ?t))))

  (:action lube
    :parameters (?b - bike ?s - stand)
    :precondition (and (on-std ?b ?s) (not (lbd ?b)))
    :effect (lbd ?b))

  (:action adj-brk
    :parameters (?b - bike ?s - stand)
    :precondition (and (on-std ?b ?s) (not (brk-ok ?b)))
    :effect (brk-ok ?b))

  (:action tag-rdy
    :parameters (?b - bike)
    :precondition (and (at-rck ?b) (not (flt ?b)) (lbd ?b) (brk-ok ?b) (not (rdy ?b)))
    :effect (rdy ?b)))
