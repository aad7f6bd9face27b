; The tall glass holds orange juice on ice; the wine glass and the short glass are empty.
; A cherry and a lemon slice are on the garnish tray.
(define (problem counter2)
  (:domain bar)
  (:instruction "Serve the orange juice with a cherry on it.")
  (:objects tall-glass wine-glass short-glass - glass
            orange-juice cola tonic-water - beverage
            cherry lemon-slice - topping)
  (:init (holds-drink tall-glass orange-juice) (iced tall-glass)
         (glass-empty wine-glass) (glass-empty short-glass)
         (in-tray cherry) (in-tray lemon-slice))
  (:goal (and (decorated tall-glass cherry) (served tall-glass))))
