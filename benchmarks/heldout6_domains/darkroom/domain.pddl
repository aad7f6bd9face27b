; darkroom -- film developing & printing
; roomLight / safeLight are fixed fixtures (constants).
; film can only be loaded into a tank in total darkness (both lights off).
; tanks are light-tight so developing is fine with lights on.
; hanging a developed film frees its tank; paper exposure + print developing
; need the room light off (safelight ok).
(define (domain darkRoom)
  (:requirements :strips :typing :negative-preconditions)
  (:types lamp film tank paper)
  (:constants roomLight safeLight - lamp)
  (:predicates
    (isOn ?l - lamp)
    (inCanister ?f - film)
    (inTank ?f - film ?t - tank)
    (tankEmpty ?t - tank)
    (developed ?f - film)
    (hanging ?f - film)
    (inBox ?p - paper)
    (exposedFrom ?p - paper ?f - film)
    (printedFrom ?p - paper ?f - film))

  (:action switchOn
    :parameters (?l - lamp)
    :precondition (not (isOn ?l))
    :effect (isOn ?l))

  (:action switchOff
    :parameters (?l - lamp)
    :precondition (isOn ?l)
    :effect (not (isOn ?l)))

  (:action loadTank
    :parameters (?f - film ?t - tank)
    :precondition (and (inCanister ?f) (tankEmpty ?t)
                       (not (isOn roomLight)) (not (isOn safeLight)))
    :effect (and (inTank ?f ?t) (not (inCanister ?f)) (not (tankEmpty ?t))))

  (:action developFilm
    :parameters (?f - film ?t - tank)
    :precondition (and (inTank ?f ?t) (not (developed ?f)))
    :effect (developed ?f))

  (:action hangUp
    :parameters (?f - film ?t - tank)
    :precondition (and (inTank ?f ?t) (developed ?f))
    :effect (and (hanging ?f) (tankEmpty ?t) (not (inTank ?f ?t))))

  (:action exposePaper
    :parameters (?p - paper ?f - film)
    :precondition (and (inBox ?p) (hanging ?f) (not (isOn roomLight)))
    :effect (and (exposedFrom ?p ?f) (not (inBox ?p))))

  (:action developPrint
    :parameters (?p - paper ?f - film)
    :precondition (and (exposedFrom ?p ?f) (not (isOn roomLight)))
    :effect (and (printedFrom ?p ?f) (not (exposedFrom ?p ?f)))))
