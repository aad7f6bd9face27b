; roomb is a hub joining rooma, roomc and roomd; the desk is in roomd.
; rooma has shelf1 (book1, book2) and shelf4; shelf2 in roomc (book3, rare);
; shelf3 in roomd (book4, already stamped).
(define (problem lib2)
  (:domain library)
  (:instruction "Stamp book3.")
  (:objects rooma roomb roomc roomd - room
            shelf1 shelf2 shelf3 shelf4 - shelf
            book1 book2 book3 book4 - book)
  (:init (at-robot roomb) (handempty)
         (connected rooma roomb) (connected roomb rooma)
         (connected roomb roomc) (connected roomc roomb)
         (connected roomb roomd) (connected roomd roomb)
         (shelfin shelf1 rooma) (shelfin shelf4 rooma)
         (shelfin shelf2 roomc) (shelfin shelf3 roomd)
         (onshelf book1 shelf1) (onshelf book2 shelf1)
         (onshelf book3 shelf2) (onshelf book4 shelf3)
         (stamped book4)
         (hasdesk roomd)
         (rare book3))
  (:goal (stamped book3)))
