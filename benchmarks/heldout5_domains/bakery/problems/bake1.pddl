; Early morning: three batches of dough in the walk-in fridge, both ovens cold and empty,
; two orders open (the cafe and the market stall).
(define (problem bake1)
  (:domain bakery)
  (:instruction "Take the sourdough out of the fridge.")
  (:objects sourdough rye-loaves baguettes - batch
            deck-oven stone-oven - oven
            cafe-order market-order - order)
  (:init (in-fridge sourdough) (in-fridge rye-loaves) (in-fridge baguettes)
         (oven-empty deck-oven) (oven-empty stone-oven)
         (order-open cafe-order) (order-open market-order))
  (:goal (on-bench sourdough)))
