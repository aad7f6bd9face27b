; reefTnk: dirty, pump on, holds lionFish, seahorse1, seahorse2. quarTnk (quarantine):
; clean, pump off, empty. puffer waits in bkt1; bkt2 empty. seahorse1 already fed.
; three flake portions left.
(define (problem aq2)
  (:domain aqKeeper)
  (:instruction "Put the puffer into the quarantine tank.")
  (:objects reefTnk quarTnk - tnk
            lionFish seahorse1 seahorse2 puffer - fish
            bkt1 bkt2 - bkt
            flk1 flk2 flk3 - food)
  (:init (pumpOn reefTnk) (tnkClean quarTnk)
         (inTnk lionFish reefTnk) (inTnk seahorse1 reefTnk) (inTnk seahorse2 reefTnk)
         (inBkt puffer bkt1) (bktEmpty bkt2)
         (fed seahorse1)
         (hasFood flk1) (hasFood flk2) (hasFood flk3))
  (:goal (inTnk puffer quarTnk)))
