"""Learned skill feasibility: p(a skill's geometric check succeeds | scene, skill, args, params).

``tamp train-feasibility DOMAIN_DIR`` generates labelled data by running the skills' own
checks on sampled scenes (:mod:`tamp.learn.data`), computes object-centric features
(:mod:`tamp.learn.features`), trains one MLP per skill (:mod:`tamp.learn.train`) and saves
it to ``DOMAIN_DIR/feasibility/`` (:mod:`tamp.learn.model`). Planners score candidate
skills with :func:`affordance` instead of running a motion planner per candidate::

    from tamp.learn import FeasibilityModel, affordance
    score = affordance("domains/tableenv/feasibility")     # or affordance(FeasibilityModel.load(...))
    score(problem.initial_scene, "pick", ("red",))          # -> 0.93

torch is imported when this package is.
"""

from tamp.learn.model import FeasibilityModel, affordance
from tamp.learn.train import roc_auc, train, train_domain

__all__ = ["FeasibilityModel", "affordance", "roc_auc", "train", "train_domain"]
