(define (problem lib2)
  (:domain library)
  (:objects shelf1 shelf2 - shelf
            desk1 desk2 - desk
            cart1 cart2 - cart
            bk-x bk-y - book
            pat1 pat2 - patron)
  (:init (cart-at cart1 shelf1) (cart-at cart2 desk2)
         (lent bk-x pat1)
         (on bk-y shelf2) (dmg bk-y)
         (pat-at pat1 desk1) (pat-at pat2 desk2))
  (:goal (lent bk-x pat2)))
