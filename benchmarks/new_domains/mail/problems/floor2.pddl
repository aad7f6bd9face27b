; A corridor: office1 - mailroom - office2. The robot is in office2 with letter3 (stamped) in its bag.
; letter1 (in office1, to office2) and letter2 (in office2, to office1) are unstamped.
(define (problem floor2)
  (:domain mail)
  (:instruction "Deliver all three letters.")
  (:objects office1 mailroom office2 - office
            letter1 letter2 letter3 - letter)
  (:init (bot-loc office2)
         (hall office1 mailroom) (hall mailroom office1)
         (hall mailroom office2) (hall office2 mailroom)
         (stamp-desk mailroom)
         (letter-at letter1 office1) (addressed-to letter1 office2)
         (letter-at letter2 office2) (addressed-to letter2 office1)
         (in-bag letter3) (stamped letter3) (addressed-to letter3 office1))
  (:goal (and (delivered letter1) (delivered letter2) (delivered letter3))))
