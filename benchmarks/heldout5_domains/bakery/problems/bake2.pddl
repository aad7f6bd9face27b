; Mid-morning: the brioche has risen on the bench, the croissant dough is still in the fridge,
; the cinnamon rolls are baking in the hot deck oven; the stone oven is cold and empty;
; the hotel and school orders are open.
(define (problem bake2)
  (:domain bakery)
  (:instruction "Leave the croissant dough to rise on the bench.")
  (:objects brioche croissants cinnamon-rolls - batch
            deck-oven stone-oven - oven
            hotel-order school-order - order)
  (:init (on-bench brioche) (risen brioche)
         (in-fridge croissants)
         (baking-in cinnamon-rolls deck-oven) (oven-hot deck-oven)
         (oven-empty stone-oven)
         (order-open hotel-order) (order-open school-order))
  (:goal (risen croissants)))
