; expect: 2:2: unexpected 'domain'; expected 'define'
(domain nodefine
  (:predicates (clear ?x)))
