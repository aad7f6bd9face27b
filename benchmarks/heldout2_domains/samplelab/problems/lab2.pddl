; A mini centrifuge on the prep bench, a big one in the spin lab, the fridge in the cold room.
; The blood tube is in the fridge; the leaf extract and an already-spun soil tube are
; on the prep bench; the urgent saliva tube is in the spin lab. The robot is in the cold room.
(define (problem lab2)
  (:domain samplelab)
  (:instruction "Spin the saliva tube.")
  (:objects prep-bench cold-room spin-lab - area
            big-centrifuge mini-centrifuge sample-fridge - instrument
            blood-tube leaf-extract soil-tube saliva-tube - tube)
  (:init (robot-in cold-room) (gripper-empty)
         (housed-in big-centrifuge spin-lab) (housed-in mini-centrifuge prep-bench)
         (housed-in sample-fridge cold-room)
         (centrifuge big-centrifuge) (centrifuge mini-centrifuge)
         (inside blood-tube sample-fridge)
         (tube-at leaf-extract prep-bench) (tube-at soil-tube prep-bench)
         (spun soil-tube)
         (tube-at saliva-tube spin-lab)
         (urgent saliva-tube))
  (:goal (spun saliva-tube)))
