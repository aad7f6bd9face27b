"""One verdict on a plan, for every planner, ``tamp compare`` and ``tamp execute``.

A plan is a success when, in this order (:class:`Verdict` names the first check to fail):

1. its steps apply from the initial state and reach the formal goal (``tamp.validate``);
2. for a problem with a scene, it carries verified geometry for exactly these steps
   (``plan.geometry``, as geometric verification writes it);
3. and the goal holds in the predicate classifiers' state of that verified final scene
   (a skill's symbolic effects can claim what its motion did not bring about).

:func:`check` gives the verdict on what a plan does, whatever its planner claims; :func:`judge`
is the verdict a run gets (a plan its planner calls unsolved is ``UNSOLVED``). The BFS
planner's geometric search and the LLM planners' final check call :func:`check` before they
call a plan solved, and ``tamp compare`` scores every run by :func:`judge`, so a planner's
``solved`` and compare's ``success`` are one decision. :func:`check_execution` is the verdict
on a run in physics (``tamp.execute``): the goal in the classifiers' state of the final
physical scene, whatever the run's own observations (learned predicates, say) reported.
"""

from __future__ import annotations

from dataclasses import dataclass
from enum import Enum
from typing import TYPE_CHECKING

from tamp.verify.outcome import final_state, goal_holds, scene_state, verified_geometry

if TYPE_CHECKING:
    from tamp.model import Problem
    from tamp.plan import Plan


class Verdict(str, Enum):
    """Why a run counts as a success or not (the first check that fails)."""

    SUCCESS = "success"
    ERROR = "error"  # the planner raised
    UNSOLVED = "unsolved"  # the planner says it found no plan
    INAPPLICABLE = "inapplicable"  # tamp.validate: a step's precondition fails
    GOAL_MISSED = "goal-missed"  # tamp.validate: the steps run but miss the formal goal
    UNVERIFIED = "unverified"  # a scene problem's plan without geometry verified for these steps
    SCENE_GOAL_MISSED = "scene-goal-missed"  # the verified final scene does not satisfy the goal
    NOT_EXECUTED = "not-executed"  # an execution in physics stopped short of the goal


@dataclass(frozen=True)
class Judgement:
    """A verdict, the fraction of the goal's conjuncts that hold where the plan ends, and why."""

    verdict: Verdict
    completion: float
    reason: str = ""

    @property
    def success(self) -> bool:
        return self.verdict is Verdict.SUCCESS

    @property
    def symbolic(self) -> bool:
        """The plan failed symbolically (its steps or its goal), not in geometry."""
        return self.verdict in (Verdict.INAPPLICABLE, Verdict.GOAL_MISSED)


SCENE_GOAL_REASON = ("the plan validates symbolically, but the goal does not hold in its verified final scene "
                     "(by the predicate classifiers)")  # fmt: skip


def check(problem: Problem, plan: Plan) -> Judgement:
    """The verdict on what ``plan`` does (its ``solved`` flag is not read)."""
    from tamp.validate import validate

    valid = validate(problem, plan.steps)
    if not valid:
        missed = valid.failed_step == len(plan.steps) + 1
        verdict = Verdict.GOAL_MISSED if missed else Verdict.INAPPLICABLE
        return Judgement(verdict, completion(problem, final_state(problem, plan)), valid.reason)
    if problem.initial_scene is not None and plan.steps and not verified_geometry(plan):
        return Judgement(Verdict.UNVERIFIED, completion(problem, final_state(problem, plan)),
                         "no geometry verified for these steps")  # fmt: skip
    state = final_state(problem, plan)
    if problem.initial_scene is not None and not goal_holds(problem, state):
        return Judgement(Verdict.SCENE_GOAL_MISSED, completion(problem, state), SCENE_GOAL_REASON)
    return Judgement(Verdict.SUCCESS, completion(problem, state))


EXECUTED_GOAL_REASON = ("the execution observed the goal, but it does not hold in the final physical scene "
                        "(by the predicate classifiers)")  # fmt: skip


def check_execution(problem: Problem, reached: bool, reason: str, scene) -> Judgement:
    """The verdict on an execution that ended in ``scene`` (the physical world's last
    observation), having ``reached`` the goal by its own observations or stopped for
    ``reason``: success only when the goal also holds in the classifiers' state of ``scene``."""
    state = scene_state(problem, scene)
    if not reached:
        return Judgement(Verdict.NOT_EXECUTED, completion(problem, state), reason)
    if not goal_holds(problem, state):
        return Judgement(Verdict.SCENE_GOAL_MISSED, completion(problem, state), EXECUTED_GOAL_REASON)
    return Judgement(Verdict.SUCCESS, completion(problem, state))


def judge(problem: Problem, plan: Plan) -> Judgement:
    """The verdict a run gets: :func:`check`, or ``UNSOLVED`` when its planner found no plan."""
    if not plan.solved:
        return Judgement(Verdict.UNSOLVED, completion(problem, final_state(problem, plan)), plan.reason)
    return check(problem, plan)


def goal_scores(problem: Problem, state) -> tuple[bool, float]:
    """(goal holds, sub-goal completion) in ``state`` (a set of ground atom tuples)."""
    state = frozenset(state)
    return goal_holds(problem, state), completion(problem, state)


def completion(problem: Problem, state) -> float:
    """The fraction of the goal's top-level conjuncts that hold in ``state`` (a ``forall``
    counts each instance, a disjunction its best disjunct)."""
    from tamp.validate import Evaluator

    return _completion(Evaluator(problem), problem.goal, frozenset(state), {})


def _completion(ev, node, state, binding) -> float:
    from tamp.model import And, Exists, Forall, Or

    if isinstance(node, And):
        parts = [(p, binding) for p in node.parts]
    elif isinstance(node, Forall):
        parts = [(node.body, b) for b in ev.bindings(node.variables, binding)]
    elif isinstance(node, Or):
        return max((_completion(ev, p, state, binding) for p in node.parts), default=0.0)
    elif isinstance(node, Exists):
        return max((_completion(ev, node.body, state, b) for b in ev.bindings(node.variables, binding)), default=0.0)
    else:
        return float(ev.holds(node, state, binding))
    if not parts:
        return 1.0
    return sum(float(ev.holds(p, state, b)) for p, b in parts) / len(parts)
