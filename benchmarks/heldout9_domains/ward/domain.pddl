; Hospital ward: waiting patients are admitted to free beds; a nurse robot checks a bedded
; patient's vitals, opens or closes the curtain round a bed, gives medication (vitals checked
; first, curtain closed), and discharges a medicated patient, which frees the bed.
(define (domain hospital_ward)
  (:requirements :strips :typing :negative-preconditions)
  (:types patient bed)
  (:predicates
    (inWaiting ?p - patient)
    (inBed ?p - patient ?b - bed)
    (bedFree ?b - bed)
    (curtainOpen ?b - bed)
    (vitalsChecked ?p - patient)
    (medicated ?p - patient)
    (discharged ?p - patient)
    (isolationBed ?b - bed))

  (:action admitPatient
    :parameters (?p - patient ?b - bed)
    :precondition (and (inWaiting ?p) (bedFree ?b))
    :effect (and (inBed ?p ?b) (not (inWaiting ?p)) (not (bedFree ?b))))

  (:action checkVitals
    :parameters (?p - patient ?b - bed)
    :precondition (inBed ?p ?b)
    :effect (vitalsChecked ?p))

  (:action openCurtain
    :parameters (?b - bed)
    :precondition (not (curtainOpen ?b))
    :effect (curtainOpen ?b))

  (:action closeCurtain
    :parameters (?b - bed)
    :precondition (curtainOpen ?b)
    :effect (not (curtainOpen ?b)))

  (:action giveMedication
    :parameters (?p - patient ?b - bed)
    :precondition (and (inBed ?p ?b) (vitalsChecked ?p) (not (curtainOpen ?b)))
    :effect (medicated ?p))

  (:action dischargePatient
    :parameters (?p - patient ?b - bed)
    :precondition (and (inBed ?p ?b) (medicated ?p))
    :effect (and (discharged ?p) (bedFree ?b) (not (inBed ?p ?b)))))
