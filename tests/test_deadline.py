"""One time budget per ``tamp.plan`` call: the Deadline, and calls that return within their limit."""

from __future__ import annotations

import math
import time
from pathlib import Path

import pytest

import tamp
from tamp.deadline import Deadline
from tamp.llm.backends.base import Generation, LanguageModel, OptionScore, ScoreResult

DOMAINS = Path(__file__).resolve().parents[1] / "domains"
TABLEENV, BLOCKS = DOMAINS / "tableenv", DOMAINS / "blocks"
# The rack of task6 moved out of the arm's reach: every symbolic plan fails verification, so
# the planner enumerates and verifies candidates until its budget runs out.
SLACK = 0.5  # s: what one uninterruptible unit of work (an IK call, a motion query's set-up) may add


@pytest.fixture(scope="module", autouse=True)
def robot_loaded():
    """Load the robot model once (meshes, collision objects: ~0.5 s cold, not interruptible and
    cached for the process), so each test measures planning, not the first load."""
    from tamp.verify.context import GeometryContext

    GeometryContext(impossible_problem().initial_scene)


def test_deadline_remaining_and_expiry():
    d = Deadline.after(0.05)
    assert d.bounded and 0 < d.remaining() <= 0.05 and not d.expired()
    time.sleep(0.06)
    assert d.expired() and d.remaining() == 0.0
    forever = Deadline.after(None)
    assert not forever.bounded and forever.remaining() == math.inf and not forever.expired()
    assert Deadline.of(d) is d  # a deadline is passed on, never restarted


def test_child_never_outlives_its_parent():
    parent = Deadline.after(0.2)
    assert parent.child(10.0).end == parent.end
    assert parent.child(0.05).end < parent.end
    half = parent.child(fraction=0.5)
    assert half.end <= parent.start + 0.2 and half.remaining() <= 0.5 * 0.2 + 1e-3
    assert Deadline.after(None).child(1.0).bounded  # a sub-budget of an unbounded call is bounded
    assert "time limit of 0.2 s" == parent.describe()


def impossible_problem():
    domain = tamp.load_domain(TABLEENV / "domain.pddl")
    text = (TABLEENV / "problems" / "task6-primary-to-rack.pddl").read_text()
    assert ":pose (0.55 -0.38 0)" in text
    return tamp.load_problem(text.replace(":pose (0.55 -0.38 0)", ":pose (1.15 -0.38 0)"), domain, seed=0)


@pytest.mark.parametrize("limit", [0.3, 1.0])
def test_geometric_plan_returns_within_its_time_limit(limit):
    problem = impossible_problem()
    start = time.perf_counter()
    plan = tamp.plan(problem, "bfs", time_limit=limit)
    wall = time.perf_counter() - start
    assert not plan.solved and plan.status == "geometry-failed"
    assert f"time limit of {limit:g} s reached" in plan.reason, plan.reason
    assert wall < limit + SLACK, f"{wall:.2f} s for a {limit} s limit"


def test_search_and_verification_share_one_limit(monkeypatch):
    """Grounding made 0.7 s slower: verification gets what is left of 1 s, not another 1 s."""
    import tamp.planning as planning

    real = planning.ground

    def slow_ground(problem):
        time.sleep(0.7)
        return real(problem)

    monkeypatch.setattr(planning, "ground", slow_ground)
    problem = impossible_problem()
    start = time.perf_counter()
    plan = tamp.plan(problem, "bfs", time_limit=1.0)
    wall = time.perf_counter() - start
    assert not plan.solved and wall < 1.0 + SLACK, f"{wall:.2f} s for a 1 s limit"  # was 1.75 s


def test_expired_deadline_flags_verification_exhausted():
    from tamp.plan import Step
    from tamp.verify.context import GeometryContext
    from tamp.verify.verifier import verify

    problem = impossible_problem()
    ctx = GeometryContext(problem.initial_scene, deadline=Deadline.after(0.0))
    result = verify(ctx, problem.initial_scene, [Step("pick", ("red",))])
    assert not result.ok and result.exhausted  # a typed flag, not a message to match
    fine = verify(GeometryContext(problem.initial_scene), problem.initial_scene, [Step("pick", ("red",))])
    assert fine.ok and not fine.exhausted


class Uniform(LanguageModel):
    """Every option equally likely, instantly: the planner's time goes to verification."""

    name = "uniform"

    def score(self, prompt: str, options: list[str]) -> ScoreResult:
        return ScoreResult([OptionScore(o, -1.0, -1.0, 1) for o in options], prompt_tokens=1)

    def generate(self, prompt: str, **kwargs) -> Generation:
        return Generation("", 1, 0)


@pytest.fixture
def slow_motions(monkeypatch):
    """Motion queries take 0.2 s more (as in a cluttered scene), so verification, not the
    language model, is what must stop at the deadline."""
    import tamp.verify.context as context

    real = context.plan_motion

    def slow_motion(*args, **kwargs):
        time.sleep(0.2)
        return real(*args, **kwargs)

    monkeypatch.setattr(context, "plan_motion", slow_motion)


def tower3():
    domain = tamp.load_domain(BLOCKS / "domain.pddl")
    return tamp.load_problem(BLOCKS / "problems" / "tower3.pddl", domain, seed=0)


def test_llm_run_verification_stops_at_the_call_deadline(slow_motions):
    """Run.verify used to give each verification a fresh budget of at least 2 s."""
    from tamp.llm.planners.common import Run

    problem = tower3()
    steps = next(tamp.enumerate_plans(problem))  # 4 feasible steps: 8 slow motions, about 2 s
    run = Run(problem, "saycan", Uniform(), None, 0.5)
    result = run.verify(steps)
    assert run.elapsed() < 0.5 + SLACK, f"{run.elapsed():.2f} s for a 0.5 s limit"
    assert not result.ok and result.exhausted
    assert run.geometry.ctx.deadline.end <= run.deadline.end  # a child never outlives the call


@pytest.mark.parametrize("planner", ["saycan", "hierarchical"])
def test_llm_planner_returns_within_its_time_limit(planner, slow_motions):
    problem = tower3()
    start = time.perf_counter()
    plan = tamp.plan(problem, planner, backend=Uniform(), time_limit=0.5, max_steps=6)
    wall = time.perf_counter() - start
    assert wall < 0.5 + SLACK, f"{wall:.2f} s for a 0.5 s limit ({plan.status}: {plan.reason})"
