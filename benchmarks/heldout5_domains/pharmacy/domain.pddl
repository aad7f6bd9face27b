; Pharmacy dispensing robot. A pending prescription (rx) names the drug it needs; it is filled at
; a fill bench from that drug's stock on the shelf, which leaves the filled vial on the bench.
; A drug that is out of stock is restocked by unpacking the delivery box it came in. Filled vials
; are labelled, then checked by the pharmacist; vials can be moved between locations, and a
; checked vial is handed to the patient at a pickup window, after which it is gone.
(define (domain pharmacy)
  (:requirements :strips :typing :negative-preconditions)
  (:types rx drg box loc)
  (:predicates
    (pnd ?r - rx)
    (nds ?r - rx ?d - drg)
    (stk ?d - drg)
    (inbx ?d - drg ?b - box)
    (at ?r - rx ?l - loc)
    (flld ?r - rx)
    (lbld ?r - rx)
    (chkd ?r - rx)
    (bnch ?l - loc)
    (wnd ?l - loc)
    (dlvd ?r - rx))

  (:action unpk
    :parameters (?d - drg ?b - box)
    :precondition (inbx ?d ?b)
    :effect (and (stk ?d) (not (inbx ?d ?b))))

  (:action fill
    :parameters (?r - rx ?d - drg ?l - loc)
    :precondition (and (pnd ?r) (nds ?r ?d) (stk ?d) (bnch ?l))
    :effect (and (flld ?r) (at ?r ?l) (not (pnd ?r))))

  (:action lbl
    :parameters (?r - rx)
    :precondition (and (flld ?r) (not (lbld ?r)))
    :effect (lbld ?r))

  (:action chk
    :parameters (?r - rx)
    :precondition (and (lbld ?r) (not (chkd ?r)))
    :effect (chkd ?r))

  (:action mv
    :parameters (?r - rx ?from - loc ?to - loc)
    :precondition (at ?r ?from)
    :effect (and (at ?r ?to) (not (at ?r ?from))))

  (:action hnd
    :parameters (?r - rx ?l - loc)
    :precondition (and (at ?r ?l) (wnd ?l) (chkd ?r))
    :effect (and (dlvd ?r) (not (at ?r ?l)))))
