"""Learned skill feasibility: p(a skill's geometric check succeeds | scene, skill, args, params).

``tamp train-feasibility DOMAIN_DIR`` generates labelled data by running the skills' own
checks on sampled scenes (:mod:`tamp.learned.feasibility.data`), computes object-centric features
(:mod:`tamp.learned.feasibility.features`), trains one MLP per skill (:mod:`tamp.learned.feasibility.train`) and saves
it to ``DOMAIN_DIR/feasibility/`` (:mod:`tamp.learned.feasibility.model`). Planners score candidate
skills with :func:`affordance` instead of running a motion planner per candidate::

    from tamp.learned.feasibility import FeasibilityModel, affordance
    score = affordance("domains/tableenv/feasibility")     # or affordance(FeasibilityModel.load(...))
    score(problem.initial_scene, "pick", ("red",))          # -> 0.93

torch is imported when one of these names is first used, not when the package is: the
``tamp`` command imports :mod:`tamp.learned.feasibility.cli` for its argument definitions on every run.
"""

from __future__ import annotations

import importlib
from typing import Any

_LAZY = {
    "FeasibilityModel": "tamp.learned.feasibility.model",
    "affordance": "tamp.learned.feasibility.model",
    "roc_auc": "tamp.learned.feasibility.train",
    "train": "tamp.learned.feasibility.train",
    "train_domain": "tamp.learned.feasibility.train",
}
__all__ = sorted(_LAZY)


def __getattr__(name: str) -> Any:
    if name not in _LAZY:
        raise AttributeError(f"module 'tamp.learned.feasibility' has no attribute {name!r}")
    value = getattr(importlib.import_module(_LAZY[name]), name)
    globals()[name] = value  # later look-ups skip this hook
    return value
