; A wine bottle, a soda can and a newspaper on the floor; green (glass), yellow (cans)
; and blue (paper) bins, all closed.
(define (problem sort1)
  (:domain recycling)
  (:instruction "Put the newspaper in the blue bin.")
  (:objects wine-bottle soda-can newspaper - item
            green-bin yellow-bin blue-bin - bin)
  (:init (gripper-free)
         (on-floor wine-bottle) (on-floor soda-can) (on-floor newspaper)
         (takes green-bin wine-bottle) (takes yellow-bin soda-can) (takes blue-bin newspaper))
  (:goal (in-bin newspaper blue-bin)))
