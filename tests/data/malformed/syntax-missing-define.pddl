; expect: TODO
(domain nodefine
  (:predicates (clear ?x)))
