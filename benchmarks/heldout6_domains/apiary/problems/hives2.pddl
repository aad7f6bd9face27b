; Afternoon: the east hive was left open, the west hive is closed. Frame f1 in the east hive is
; capped, f2 there was already uncapped, f3 in the west hive is capped. The electric extractor
; still has honey from the last spin, the hand-crank one is empty. Three empty jars and one
; gift jar that is already full.
(define (problem hives2)
  (:domain apiary)
  (:instruction "Pour the honey from the electric extractor into jar1.")
  (:objects east-hive west-hive - hive
            f1 f2 f3 - frame
            hand-crank electric - extractor
            jar1 jar2 jar3 gift-jar - jar)
  (:init (hands-free) (hive-open east-hive)
         (frame-in f1 east-hive) (frame-in f2 east-hive) (frame-in f3 west-hive)
         (capped f1) (open-comb f2) (capped f3)
         (honey-in electric)
         (jar-empty jar1) (jar-empty jar2) (jar-empty jar3) (jar-full gift-jar))
  (:goal (jar-full jar1)))
