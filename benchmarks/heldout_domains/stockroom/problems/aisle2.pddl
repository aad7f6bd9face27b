; dock - shelfa - shelfb in a row, and shelfc off the dock. The robot is at shelfa;
; box1 is on shelfb, tub1 on shelfc, box2 and tub2 on the dock.
(define (problem aisle2)
  (:domain stockroom)
  (:instruction "Bring box2 to shelfb.")
  (:objects dock shelfa shelfb shelfc - loc
            box1 box2 - box
            tub1 tub2 - tub)
  (:init (at shelfa) (free)
         (adj dock shelfa) (adj shelfa dock)
         (adj shelfa shelfb) (adj shelfb shelfa)
         (adj dock shelfc) (adj shelfc dock)
         (on box1 shelfb) (on box2 dock) (on tub1 shelfc) (on tub2 dock))
  (:goal (on box2 shelfb)))
