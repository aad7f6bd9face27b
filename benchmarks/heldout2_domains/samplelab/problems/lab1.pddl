; Three areas; the big centrifuge is in the spin lab, the sample fridge in the cold room.
; The blood tube (urgent) and the soil tube stand on the prep bench, with the robot.
(define (problem lab1)
  (:domain samplelab)
  (:instruction "Spin the soil tube.")
  (:objects prep-bench cold-room spin-lab - area
            big-centrifuge sample-fridge - instrument
            blood-tube soil-tube - tube)
  (:init (robot-in prep-bench) (gripper-empty)
         (housed-in big-centrifuge spin-lab) (housed-in sample-fridge cold-room)
         (centrifuge big-centrifuge)
         (tube-at blood-tube prep-bench) (tube-at soil-tube prep-bench)
         (urgent blood-tube))
  (:goal (spun soil-tube)))
