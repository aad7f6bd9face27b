; Apiary robot: smokes the bees and opens hives, lifts frames out of open hives (one frame
; at a time), scrapes the wax caps off a held frame, spins an uncapped frame in an empty
; honey extractor (the frame stays in hand), pours the extractor's honey into an empty jar
; (hands must be free), puts frames back into any open hive and closes hives again (a hive
; can only be closed with empty hands). Each extractor holds one frame's worth of honey.
; The :text templates are used in LLM prompts.
(define (domain apiary)
  (:requirements :strips :typing :negative-preconditions)
  (:types hive frame extractor jar)
  (:predicates
    (hive-open ?h - hive)                    :text "the lid of {?h} is off"
    (frame-in ?f - frame ?h - hive)          :text "{?f} hangs in {?h}"
    (holding ?f - frame)                     :text "the robot is holding {?f}"
    (hands-free)                             :text "the robot's hands are empty"
    (capped ?f - frame)                      :text "the honey in {?f} is sealed under wax caps"
    (open-comb ?f - frame)                   :text "the comb of {?f} has been uncapped and is full of honey"
    (extracted ?f - frame)                   :text "{?f} has been spun out in an extractor"
    (honey-in ?x - extractor)                :text "{?x} has fresh honey in it"
    (jar-empty ?j - jar)                     :text "{?j} is empty"
    (jar-full ?j - jar)                      :text "{?j} is filled with honey")

  (:skill open-hive
    :parameters (?h - hive)
    :text "puff smoke into {?h} and lift its lid off"
    :precondition (not (hive-open ?h))
    :effect (hive-open ?h))

  (:skill close-hive
    :parameters (?h - hive)
    :text "put the lid back on {?h}"
    :precondition (and (hive-open ?h) (hands-free))
    :effect (not (hive-open ?h)))

  (:skill lift-frame
    :parameters (?f - frame ?h - hive)
    :text "lift {?f} out of {?h}"
    :precondition (and (frame-in ?f ?h) (hive-open ?h) (hands-free))
    :effect (and (holding ?f) (not (frame-in ?f ?h)) (not (hands-free))))

  (:skill return-frame
    :parameters (?f - frame ?h - hive)
    :text "slot {?f} back into {?h}"
    :precondition (and (holding ?f) (hive-open ?h))
    :effect (and (frame-in ?f ?h) (hands-free) (not (holding ?f))))

  (:skill uncap
    :parameters (?f - frame)
    :text "scrape the wax caps off {?f}"
    :precondition (and (holding ?f) (capped ?f))
    :effect (and (open-comb ?f) (not (capped ?f))))

  (:skill extract
    :parameters (?f - frame ?x - extractor)
    :text "spin the honey out of {?f} in {?x}"
    :precondition (and (holding ?f) (open-comb ?f) (not (honey-in ?x)))
    :effect (and (extracted ?f) (honey-in ?x) (not (open-comb ?f))))

  (:skill fill-jar
    :parameters (?j - jar ?x - extractor)
    :text "pour the honey from {?x} into {?j}"
    :precondition (and (honey-in ?x) (jar-empty ?j) (hands-free))
    :effect (and (jar-full ?j) (not (jar-empty ?j)) (not (honey-in ?x)))))
