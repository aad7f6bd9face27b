"""tamp: symbolic-geometric task and motion planning.

The data flow: domain + problem files -> :func:`load_domain` / :func:`load_problem`
-> grounding -> a planner registered by name (:func:`plan`) -> a :class:`Plan`
-> :func:`validate`.
"""

from tamp.errors import SourcePos, TampError
from tamp.grounding import GroundTask, ground
from tamp.lang import check_domain, check_problem, load_domain, load_problem, parse_effect, parse_formula
from tamp.model import Domain, Parameter, Predicate, Problem, Skill
from tamp.plan import Plan, PlanStatus, Step, parse_plan
from tamp.planning import PLANNERS, enumerate_plans, plan, register_planner
from tamp.validate import ValidationResult, validate
from tamp.version import __version__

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
