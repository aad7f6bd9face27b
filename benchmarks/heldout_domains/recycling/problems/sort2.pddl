; A jam jar and a milk jug on the floor; the yellow bin is open and holds a soda can and,
; wrongly, a cereal box that belongs in the blue (paper) bin. Green and blue bins closed.
(define (problem sort2)
  (:domain recycling)
  (:instruction "Put the milk jug in the yellow bin.")
  (:objects jam-jar milk-jug cereal-box soda-can - item
            green-bin yellow-bin blue-bin - bin)
  (:init (gripper-free)
         (on-floor jam-jar) (on-floor milk-jug)
         (in-bin cereal-box yellow-bin) (in-bin soda-can yellow-bin)
         (lid-open yellow-bin)
         (takes green-bin jam-jar) (takes blue-bin cereal-box)
         (takes yellow-bin milk-jug) (takes yellow-bin soda-can))
  (:goal (in-bin milk-jug yellow-bin)))
