; shelfa and shelfb both open onto the dock. The robot is at shelfb holding box3;
; box1 is on shelfa and tub1 on the dock.
(define (problem aisle3)
  (:domain stockroom)
  (:instruction "Put box3 on shelfa.")
  (:objects dock shelfa shelfb - loc
            box1 box3 - box
            tub1 - tub)
  (:init (at shelfb) (hold box3)
         (adj dock shelfa) (adj shelfa dock)
         (adj dock shelfb) (adj shelfb dock)
         (on box1 shelfa) (on tub1 dock))
  (:goal (on box3 shelfa)))
