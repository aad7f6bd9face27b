; expect: 3:26: unsupported requirement :teleportation
(define (domain unknown)
  (:requirements :strips :teleportation)
  (:predicates (clear ?x)))
