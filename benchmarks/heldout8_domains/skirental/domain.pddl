; ski rental shop
;   ski-on-rack  = ski stands in a rack        has-ski   = customer has rented that ski
;   boot-on-shelf = boot is on the boot shelf  has-boot  = customer has rented that boot
;   waxed / unwaxed = ski base freshly waxed or not
;   no-skis / no-boots = customer currently rents no ski / no boot
; a customer rents at most one ski and one boot at a time. only waxed skis are rented out;
; a returned ski goes into any rack and needs waxing again; skis are waxed in a rack.
(define (domain ski-rental)
  (:requirements :strips :typing)
  (:types customer ski boot rack)
  (:predicates
    (ski-on-rack ?s - ski ?r - rack)
    (boot-on-shelf ?b - boot)
    (has-ski ?c - customer ?s - ski)
    (has-boot ?c - customer ?b - boot)
    (waxed ?s - ski)
    (unwaxed ?s - ski)
    (no-skis ?c - customer)
    (no-boots ?c - customer))

  (:action rent-ski
    :parameters (?s - ski ?r - rack ?c - customer)
    :precondition (and (ski-on-rack ?s ?r) (waxed ?s) (no-skis ?c))
    :effect (and (has-ski ?c ?s) (not (ski-on-rack ?s ?r)) (not (no-skis ?c))))

  (:action return-ski
    :parameters (?s - ski ?r - rack ?c - customer)
    :precondition (has-ski ?c ?s)
    :effect (and (ski-on-rack ?s ?r) (no-skis ?c) (unwaxed ?s)
                 (not (has-ski ?c ?s)) (not (waxed ?s))))

  (:action wax-ski
    :parameters (?s - ski ?r - rack)
    :precondition (and (ski-on-rack ?s ?r) (unwaxed ?s))
    :effect (and (waxed ?s) (not (unwaxed ?s))))

  (:action rent-boot
    :parameters (?b - boot ?c - customer)
    :precondition (and (boot-on-shelf ?b) (no-boots ?c))
    :effect (and (has-boot ?c ?b) (not (boot-on-shelf ?b)) (not (no-boots ?c))))

  (:action return-boot
    :parameters (?b - boot ?c - customer)
    :precondition (has-boot ?c ?b)
    :effect (and (boot-on-shelf ?b) (no-boots ?c) (not (has-boot ?c ?b)))))
