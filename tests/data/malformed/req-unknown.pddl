; expect: TODO
(define (domain unknown)
  (:requirements :strips :teleportation)
  (:predicates (clear ?x)))
