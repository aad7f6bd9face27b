; Three galleries. The robot waits in the main hall with an empty trolley.
; The bronze horse and the (fragile) jade vase stand in the storeroom; the marble bust
; is on show in the east wing. Only the bust is polished.
(define (problem mus1)
  (:domain museum)
  (:instruction "Polish the bronze-horse.")
  (:objects main-hall storeroom east-wing - gallery
            bronze-horse jade-vase marble-bust - exhibit)
  (:init (curator-at main-hall) (trolley-empty)
         (sitting-in bronze-horse storeroom) (sitting-in jade-vase storeroom)
         (displayed marble-bust east-wing)
         (polished marble-bust)
         (fragile jade-vase))
  (:goal (polished bronze-horse)))
