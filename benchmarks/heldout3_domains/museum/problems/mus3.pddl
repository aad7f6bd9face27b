; Four galleries. The robot is in the east wing, trolley empty. The marble bust and the
; bronze horse are on show in the main hall; the jade vase and the gold mask stand in the
; storeroom; the stone tablet stands in the sculpture court.
; The bust, the horse and the mask are polished; the vase and the mask are fragile.
(define (problem mus3)
  (:domain museum)
  (:instruction "Set the stone-tablet down in the main-hall.")
  (:objects main-hall storeroom sculpture-court east-wing - gallery
            marble-bust bronze-horse jade-vase gold-mask stone-tablet - exhibit)
  (:init (curator-at east-wing) (trolley-empty)
         (displayed marble-bust main-hall) (displayed bronze-horse main-hall)
         (sitting-in jade-vase storeroom) (sitting-in gold-mask storeroom)
         (sitting-in stone-tablet sculpture-court)
         (polished marble-bust) (polished bronze-horse) (polished gold-mask)
         (fragile jade-vase) (fragile gold-mask))
  (:goal (sitting-in stone-tablet main-hall)))
