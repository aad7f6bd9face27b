; tnkA: clean, pump on, holds angelFish. tnkB: dirty, pump off, holds catFish (fed).
; tnkC: dirty, pump on, holds neonTetra1 and neonTetra2. one bucket (bkt1), empty.
; two pellet portions (plt1, plt2).
(define (problem aq3)
  (:domain aqKeeper)
  (:instruction "Scrub tnkB.")
  (:objects tnkA tnkB tnkC - tnk
            angelFish catFish neonTetra1 neonTetra2 - fish
            bkt1 - bkt
            plt1 plt2 - food)
  (:init (tnkClean tnkA) (pumpOn tnkA) (pumpOn tnkC)
         (inTnk angelFish tnkA) (inTnk catFish tnkB)
         (inTnk neonTetra1 tnkC) (inTnk neonTetra2 tnkC)
         (fed catFish) (bktEmpty bkt1)
         (hasFood plt1) (hasFood plt2))
  (:goal (tnkClean tnkB)))
