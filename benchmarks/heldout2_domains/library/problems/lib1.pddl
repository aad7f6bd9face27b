; Three rooms in a row: rooma (desk, shelf1) - roomb (shelf2) - roomc (shelf3).
; One book per shelf; book3 is rare. Nothing stamped yet.
(define (problem lib1)
  (:domain library)
  (:instruction "Stamp book1.")
  (:objects rooma roomb roomc - room
            shelf1 shelf2 shelf3 - shelf
            book1 book2 book3 - book)
  (:init (at-robot rooma) (handempty)
         (connected rooma roomb) (connected roomb rooma)
         (connected roomb roomc) (connected roomc roomb)
         (shelfin shelf1 rooma) (shelfin shelf2 roomb) (shelfin shelf3 roomc)
         (onshelf book1 shelf1) (onshelf book2 shelf2) (onshelf book3 shelf3)
         (hasdesk rooma)
         (rare book3))
  (:goal (stamped book1)))
