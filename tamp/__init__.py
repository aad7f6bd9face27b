"""tamp: symbolic-geometric task and motion planning.

The data flow: domain + problem files -> :func:`load_domain` / :func:`load_problem`
-> grounding -> a planner registered by name (:func:`plan`) -> a :class:`Plan`
-> :func:`validate`; :func:`execute` runs the task closed-loop in PyBullet physics.
"""

import importlib as _importlib
import types as _types

from tamp.errors import SourcePos, TampError
from tamp.grounding import GroundTask, ground
from tamp.lang import check_domain, check_problem, load_domain, load_problem, parse_effect, parse_formula
from tamp.model import Domain, Parameter, Predicate, Problem, Skill
from tamp.plan import Plan, PlanStatus, Step, parse_plan
from tamp.planning import PLANNERS, enumerate_plans, plan, register_planner
from tamp.validate import ValidationResult, validate
from tamp.version import __version__


class _ExecuteModule(_types.ModuleType):
    """``tamp.execute`` is both the package and the call ``tamp.execute(problem, ...)``: a
    function of that name would be replaced by the package as soon as any of its modules is
    imported. The call imports the executor (and PyBullet) only when made; importlib, because
    the package is an app layer above this facade."""

    def __call__(self, *args, **kwargs):
        """:func:`tamp.execute.algorithm.execute`."""
        return _importlib.import_module("tamp.execute.algorithm").execute(*args, **kwargs)


execute = _importlib.import_module("tamp.execute")  # its __init__ is a docstring: cheap
execute.__class__ = _ExecuteModule

__all__ = [
    "PLANNERS",
    "Domain",
    "GroundTask",
    "Parameter",
    "Plan",
    "PlanStatus",
    "Predicate",
    "Problem",
    "Skill",
    "SourcePos",
    "Step",
    "TampError",
    "ValidationResult",
    "check_domain",
    "check_problem",
    "enumerate_plans",
    "execute",
    "ground",
    "load_domain",
    "load_problem",
    "parse_effect",
    "parse_formula",
    "parse_plan",
    "plan",
    "register_planner",
    "validate",
]
