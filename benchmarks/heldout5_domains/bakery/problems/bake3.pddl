; Late morning: the focaccia is baked and cooling on the rack; the rye dough is on the bench but
; has not risen; the bagel dough is in the fridge; the scones were baked and already boxed for
; the wedding order; the deck oven is hot and empty, the stone oven cold and empty; the deli
; order is open.
(define (problem bake3)
  (:domain bakery)
  (:instruction "Bake the rye loaves.")
  (:objects focaccia rye-loaves bagels scones - batch
            deck-oven stone-oven - oven
            deli-order wedding-order - order)
  (:init (baked focaccia) (on-rack focaccia)
         (on-bench rye-loaves)
         (in-fridge bagels)
         (baked scones) (boxed-for scones wedding-order)
         (oven-hot deck-oven) (oven-empty deck-oven) (oven-empty stone-oven)
         (order-open deli-order))
  (:goal (baked rye-loaves)))
