; dock - shelfa - shelfb in a row. The robot is at the dock; box1 and box2 wait on the dock, tub1 is on shelfb.
(define (problem aisle1)
  (:domain stockroom)
  (:instruction "Put box1 on shelfa.")
  (:objects dock shelfa shelfb - loc
            box1 box2 - box
            tub1 - tub)
  (:init (at dock) (free)
         (adj dock shelfa) (adj shelfa dock)
         (adj shelfa shelfb) (adj shelfb shelfa)
         (on box1 dock) (on box2 dock) (on tub1 shelfb))
  (:goal (on box1 shelfa)))
