; Four galleries. The robot is in the storeroom with the silk tapestry already on its
; trolley. The dinosaur skull stands in the sculpture court, the porcelain teapot in the
; storeroom; the oil landscape is on show in the west wing.
; The tapestry and the landscape are polished; the teapot and the tapestry are fragile.
(define (problem mus2)
  (:domain museum)
  (:instruction "Put the silk-tapestry on show in the west-wing.")
  (:objects main-hall storeroom sculpture-court west-wing - gallery
            silk-tapestry dinosaur-skull porcelain-teapot oil-landscape - exhibit)
  (:init (curator-at storeroom) (carrying silk-tapestry)
         (sitting-in dinosaur-skull sculpture-court) (sitting-in porcelain-teapot storeroom)
         (displayed oil-landscape west-wing)
         (polished silk-tapestry) (polished oil-landscape)
         (fragile porcelain-teapot) (fragile silk-tapestry))
  (:goal (displayed silk-tapestry west-wing)))
