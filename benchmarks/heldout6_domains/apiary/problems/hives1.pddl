; Morning round: both hives closed, two capped frames in the north hive and one in the south
; hive, one extractor standing empty, a small and a large jar ready on the bench.
(define (problem hives1)
  (:domain apiary)
  (:instruction "Open the north hive.")
  (:objects north-hive south-hive - hive
            frame-a frame-b frame-c - frame
            steel-extractor - extractor
            small-jar large-jar - jar)
  (:init (hands-free)
         (frame-in frame-a north-hive) (frame-in frame-b north-hive) (frame-in frame-c south-hive)
         (capped frame-a) (capped frame-b) (capped frame-c)
         (jar-empty small-jar) (jar-empty large-jar))
  (:goal (hive-open north-hive)))
