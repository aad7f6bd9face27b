; Four areas; the cold room has a sample fridge and a deep freezer, the spin lab a big
; centrifuge. The blood tube sits spun inside the centrifuge; the urgent plasma tube waits
; at the reception desk, where the robot stands holding the soil tube.
(define (problem lab3)
  (:domain samplelab)
  (:instruction "Put the plasma tube in the deep freezer.")
  (:objects reception-desk prep-bench cold-room spin-lab - area
            big-centrifuge sample-fridge deep-freezer - instrument
            blood-tube plasma-tube soil-tube - tube)
  (:init (robot-in reception-desk) (gripping soil-tube)
         (housed-in big-centrifuge spin-lab)
         (housed-in sample-fridge cold-room) (housed-in deep-freezer cold-room)
         (centrifuge big-centrifuge)
         (inside blood-tube big-centrifuge) (spun blood-tube)
         (tube-at plasma-tube reception-desk)
         (urgent plasma-tube))
  (:goal (inside plasma-tube deep-freezer)))
