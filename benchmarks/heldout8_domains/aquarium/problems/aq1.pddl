; tnk1: clean, pump on, holds clownFish and blueTang. tnk2: dirty, pump on, holds goby1.
; both buckets empty, two food portions (flakePack, pelletPack). nobody fed yet.
(define (problem aq1)
  (:domain aqKeeper)
  (:instruction "Net goby1 into bkt1.")
  (:objects tnk1 tnk2 - tnk
            clownFish blueTang goby1 - fish
            bkt1 bkt2 - bkt
            flakePack pelletPack - food)
  (:init (tnkClean tnk1) (pumpOn tnk1) (pumpOn tnk2)
         (inTnk clownFish tnk1) (inTnk blueTang tnk1) (inTnk goby1 tnk2)
         (bktEmpty bkt1) (bktEmpty bkt2)
         (hasFood flakePack) (hasFood pelletPack))
  (:goal (inBkt goby1 bkt1)))
