; expect: 5:11: type box inherits from itself: box -> bin -> box
(define (domain cycle)
  (:requirements :typing)
  (:types crate - box
          box - bin
          bin - box)
  (:predicates (clear ?x - crate)))
