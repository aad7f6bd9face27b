; Two empty glasses, cola and lemonade, a lime wedge and a mint sprig on the garnish tray.
(define (problem counter1)
  (:domain bar)
  (:instruction "Pour cola into the tall glass.")
  (:objects tall-glass short-glass - glass
            cola lemonade - beverage
            lime-wedge mint-sprig - topping)
  (:init (glass-empty tall-glass) (glass-empty short-glass)
         (in-tray lime-wedge) (in-tray mint-sprig))
  (:goal (holds-drink tall-glass cola)))
