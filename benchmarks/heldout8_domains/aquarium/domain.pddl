; aquarium keeper
;   inTnk f t   fish f swims in tank t        inBkt f b  fish f is in transfer bucket b
;   bktEmpty b  bucket b holds no fish        tnkClean t tank t has been scrubbed clean
;   pumpOn t    tank t's filter pump runs     fed f      fish f has been fed
;   hasFood p   food portion p not used yet
; netFish: tank -> empty bucket. relFish: bucket -> a CLEAN tank only.
; scrubTnk: only a dirty tank whose pump is OFF. feeding dirties the tank, uses one portion,
; and a fish is fed once.
(define (domain aqKeeper)
  (:requirements :strips :typing :negative-preconditions)
  (:types fish tnk bkt food)
  (:predicates
    (inTnk ?f - fish ?t - tnk)
    (inBkt ?f - fish ?b - bkt)
    (bktEmpty ?b - bkt)
    (tnkClean ?t - tnk)
    (pumpOn ?t - tnk)
    (fed ?f - fish)
    (hasFood ?p - food))

  (:action netFish
    :parameters (?f - fish ?t - tnk ?b - bkt)
    :precondition (and (inTnk ?f ?t) (bktEmpty ?b))
    :effect (and (inBkt ?f ?b) (not (inTnk ?f ?t)) (not (bktEmpty ?b))))

  (:action relFish
    :parameters (?f - fish ?b - bkt ?t - tnk)
    :precondition (and (inBkt ?f ?b) (tnkClean ?t))
    :effect (and (inTnk ?f ?t) (bktEmpty ?b) (not (inBkt ?f ?b))))

  (:action scrubTnk
    :parameters (?t - tnk)
    :precondition (and (not (tnkClean ?t)) (not (pumpOn ?t)))
    :effect (tnkClean ?t))

  (:action pumpStart
    :parameters (?t - tnk)
    :precondition (not (pumpOn ?t))
    :effect (pumpOn ?t))

  (:action pumpStop
    :parameters (?t - tnk)
    :precondition (pumpOn ?t)
    :effect (not (pumpOn ?t)))

  (:action feedFish
    :parameters (?f - fish ?t - tnk ?p - food)
    :precondition (and (inTnk ?f ?t) (hasFood ?p) (not (fed ?f)))
    :effect (and (fed ?f) (not (hasFood ?p)) (not (tnkClean ?t)))))
