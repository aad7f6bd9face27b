; mailroom (stamp desk) - office1, mailroom - office2 - office3. The robot is in the mailroom.
; letter1 lies in office1, unstamped, addressed to office3; letter2 lies in the mailroom, stamped, addressed to office2.
(define (problem floor1)
  (:domain mail)
  (:instruction "Deliver letter2.")
  (:objects mailroom office1 office2 office3 - office
            letter1 letter2 - letter)
  (:init (bot-loc mailroom)
         (hall mailroom office1) (hall office1 mailroom)
         (hall mailroom office2) (hall office2 mailroom)
         (hall office2 office3) (hall office3 office2)
         (stamp-desk mailroom)
         (letter-at letter1 office1) (addressed-to letter1 office3)
         (letter-at letter2 mailroom) (addressed-to letter2 office2) (stamped letter2))
  (:goal (delivered letter2)))
