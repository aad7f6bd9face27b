; A valid untyped domain: problem-*.pddl files are checked against it (unless their
; "; domain:" header names another file). Not malformed; the corpus test skips _*.pddl.
(define (domain corpus)
  (:requirements :strips)
  (:constants table)
  (:predicates (on ?x ?y) (clear ?x) (holding ?x) (handempty))
  (:action pick
    :parameters (?x ?y)
    :precondition (and (on ?x ?y) (clear ?x) (handempty))
    :effect (and (holding ?x) (clear ?y) (not (on ?x ?y)) (not (handempty)))
    :text "pick up {?x} from {?y}"))
