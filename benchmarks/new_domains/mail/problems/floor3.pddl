; A ring of offices: office1 - office2 - office3 - office4 - office1; the stamp desk is in office3.
; The robot is in office1. letter1 was delivered to office4 already; letter2 waits in office2 (to office4).
(define (problem floor3)
  (:domain mail)
  (:instruction "Deliver letter2.")
  (:objects office1 office2 office3 office4 - office
            letter1 letter2 - letter)
  (:init (bot-loc office1)
         (hall office1 office2) (hall office2 office1)
         (hall office2 office3) (hall office3 office2)
         (hall office3 office4) (hall office4 office3)
         (hall office4 office1) (hall office1 office4)
         (stamp-desk office3)
         (letter-at letter1 office4) (addressed-to letter1 office4) (stamped letter1) (delivered letter1)
         (letter-at letter2 office2) (addressed-to letter2 office4))
  (:goal (delivered letter2)))
