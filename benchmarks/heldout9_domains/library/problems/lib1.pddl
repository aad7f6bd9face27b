(define (problem lib1)
  (:domain library)
  (:objects shelf1 shelf2 shelf3 - shelf
            desk1 - desk
            cart1 - cart
            bk-a bk-b bk-c - book
            pat1 - patron)
  (:init (cart-at cart1 desk1)
         (on bk-a shelf1) (on bk-b shelf2) (on bk-c desk1)
         (dmg bk-b)
         (pat-at pat1 desk1))
  (:goal (lent bk-a pat1)))
