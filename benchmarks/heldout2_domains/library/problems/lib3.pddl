; Four rooms in a row: rooma (desk, shelf1) - roomb (shelf2) - roomc - roomd (shelf3).
; The robot is in roomc holding book2; book1 (rare) and book3 are on shelf3.
(define (problem lib3)
  (:domain library)
  (:instruction "Stamp book1.")
  (:objects rooma roomb roomc roomd - room
            shelf1 shelf2 shelf3 - shelf
            book1 book2 book3 - book)
  (:init (at-robot roomc) (holding book2)
         (connected rooma roomb) (connected roomb rooma)
         (connected roomb roomc) (connected roomc roomb)
         (connected roomc roomd) (connected roomd roomc)
         (shelfin shelf1 rooma) (shelfin shelf2 roomb) (shelfin shelf3 roomd)
         (onshelf book1 shelf3) (onshelf book3 shelf3)
         (hasdesk rooma)
         (rare book1))
  (:goal (stamped book1)))
