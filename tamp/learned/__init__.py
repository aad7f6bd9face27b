"""The learned components: each is trained from the project's own planners and replaces or
checks a hand-written part.

- :mod:`tamp.learned.feasibility`: per-skill geometric feasibility (SayCan's affordance,
  Text2Motion's S_geo), ``tamp train-feasibility``;
- :mod:`tamp.learned.predicates`: point-cloud predicate classifiers for Observe(),
  ``tamp train-predicates``;
- :mod:`tamp.learned.skills`: skill policies and termination classifiers from
  demonstrations, ``tamp train-skills``;
- :mod:`tamp.learned.domain_folder`: the domain folder each trains on.

The language model's adapters are trained in the LLM wing (``tamp train-llm``).
"""
