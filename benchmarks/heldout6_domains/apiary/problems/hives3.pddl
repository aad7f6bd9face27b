; Mid-harvest: the robot is holding frame-x, still capped, lifted from the meadow hive, which
; is open. The hilltop hive is closed with frame-y and frame-z in it (both capped).
; One extractor, empty; a honey pot and a mason jar, both empty.
(define (problem hives3)
  (:domain apiary)
  (:instruction "Uncap frame-x.")
  (:objects meadow-hive hilltop-hive - hive
            frame-x frame-y frame-z - frame
            steel-extractor - extractor
            honey-pot mason-jar - jar)
  (:init (holding frame-x) (capped frame-x) (hive-open meadow-hive)
         (frame-in frame-y hilltop-hive) (frame-in frame-z hilltop-hive)
         (capped frame-y) (capped frame-z)
         (jar-empty honey-pot) (jar-empty mason-jar))
  (:goal (open-comb frame-x)))
