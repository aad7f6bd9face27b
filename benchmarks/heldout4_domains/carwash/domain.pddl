; Car-wash robot: drives queued cars into free wash bays, lathers and rinses them (rinsing
; removes the mud but leaves the car wet), blow-dries them, waxes dry clean cars with a tin
; of wax from the shelf (each tin is used up on one car), and hands cars back to their owners,
; which frees the bay. Owners only take back cars that are clean, dry and free of soap.
; A car that has been handed back is gone and cannot be worked on.
; The :text templates are used in LLM prompts.
(define (domain carwash)
  (:requirements :strips :typing :negative-preconditions)
  (:types car bay wax)
  (:predicates
    (car-waiting ?c - car)                 :text "{?c} is waiting in the queue outside"
    (car-in-bay ?c - car ?b - bay)         :text "{?c} is parked in {?b}"
    (bay-free ?b - bay)                    :text "{?b} is free"
    (muddy ?c - car)                       :text "{?c} is muddy"
    (soaped ?c - car)                      :text "{?c} is covered in soap"
    (wet ?c - car)                         :text "{?c} is wet"
    (waxed-with ?c - car ?w - wax)         :text "{?c} has been polished with {?w}"
    (wax-on-shelf ?w - wax)                :text "{?w} is on the supply shelf"
    (handed-back ?c - car)                 :text "{?c} has been handed back to its owner")

  (:skill drive-into-bay
    :parameters (?c - car ?b - bay)
    :text "drive {?c} from the queue into {?b}"
    :precondition (and (car-waiting ?c) (bay-free ?b))
    :effect (and (car-in-bay ?c ?b) (not (car-waiting ?c)) (not (bay-free ?b))))

  (:skill lather
    :parameters (?c - car ?b - bay)
    :text "spray foam soap all over {?c} in {?b}"
    :precondition (and (car-in-bay ?c ?b) (not (soaped ?c)))
    :effect (soaped ?c))

  (:skill rinse
    :parameters (?c - car ?b - bay)
    :text "rinse the soap and dirt off {?c} in {?b}"
    :precondition (and (car-in-bay ?c ?b) (soaped ?c))
    :effect (and (wet ?c) (not (soaped ?c)) (not (muddy ?c))))

  (:skill blow-dry
    :parameters (?c - car ?b - bay)
    :text "blow-dry {?c} in {?b}"
    :precondition (and (car-in-bay ?c ?b) (wet ?c))
    :effect (not (wet ?c)))

  (:skill apply-wax
    :parameters (?c - car ?b - bay ?w - wax)
    :text "polish {?c} in {?b} with {?w} from the shelf"
    :precondition (and (car-in-bay ?c ?b) (wax-on-shelf ?w)
                       (not (muddy ?c)) (not (soaped ?c)) (not (wet ?c)))
    :effect (and (waxed-with ?c ?w) (not (wax-on-shelf ?w))))

  (:skill hand-back
    :parameters (?c - car ?b - bay)
    :text "hand {?c} in {?b} back to its owner"
    :precondition (and (car-in-bay ?c ?b) (not (muddy ?c)) (not (soaped ?c)) (not (wet ?c)))
    :effect (and (handed-back ?c) (bay-free ?b) (not (car-in-bay ?c ?b)))))
