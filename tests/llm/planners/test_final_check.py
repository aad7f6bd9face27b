"""An LLM planner's plan counts as solved only when it verifies geometrically and reaches
the formal goal: these fail if the final check skips geometry, trusts a search's word
without its replay data, or stops at a predicted goal set that is not the formal goal."""

from __future__ import annotations

from pathlib import Path

import pytest

import tamp
from tamp.llm.planners.common import Run
from tamp.plan import Plan, Step

TABLEENV = Path(__file__).resolve().parents[3] / "domains" / "tableenv"


def load(name: str, seed: int = 0):
    return tamp.load_problem(TABLEENV / "problems" / name, tamp.load_domain(TABLEENV / "domain.pddl"), seed=seed)


@pytest.fixture(scope="module")
def model():
    from tamp.llm.backends.factory import make_backend

    return make_backend("local", dtype="float32", adapter="none")


OUT_OF_REACH = [Step("pick", ("red",)), Step("place", ("red", "rack"))]  # task 4: red is too far to pick


def test_a_plan_that_fails_geometry_is_not_solved(model):
    problem = load("task4-out-of-reach.pddl")
    assert tamp.validate(problem, Plan(OUT_OF_REACH, "x", True, "solved")).valid  # symbolically it reaches the goal
    run = Run(problem, "saycan", model, 0, 60)
    plan = run.finish(list(OUT_OF_REACH))
    assert not plan.solved and plan.status == "geometry-failed" and plan.geometry is None
    assert "pick" in plan.reason


def test_a_search_result_without_replay_data_is_verified_again(model):
    problem = load("task4-out-of-reach.pddl")
    run = Run(problem, "llmp", model, 0, 60)
    claimed = Plan(list(OUT_OF_REACH), "bfs", True, "solved")  # says solved, carries no verification
    plan = run.finish(list(OUT_OF_REACH), verified=claimed)
    assert not plan.solved and plan.status == "geometry-failed"
    other = Plan([Step("pick", ("hook",))], "bfs", True, "solved", geometry={"steps": []})  # other steps
    assert not run.finish(list(OUT_OF_REACH), verified=other).solved


def test_a_verified_search_plan_is_kept_with_its_replay_data(model):
    problem = load("task5-two-to-rack.pddl")
    found = tamp.plan(problem, "bfs", seed=0)
    assert found.solved and found.geometry is not None
    run = Run(problem, "llmp", model, 0, 60)
    plan = run.finish(list(found.steps), verified=found)
    assert plan.solved and plan.geometry is found.geometry
    assert plan.stats["geometry"] == found.stats["geometry"]
    assert run.geometry.verifications == 0  # not verified a second time


def test_text2motion_reaching_a_predicted_set_that_is_not_the_goal_is_not_solved(model):
    problem = load("task5-two-to-rack.pddl")  # two boxes on the rack
    plan = tamp.plan(problem, "text2motion", backend=model, seed=0, goals="[['on(red, rack)']]", top_k=6, beam=6,
                     max_steps=2, time_limit=120, adapter=False)  # fmt: skip
    assert not plan.solved and plan.status == "goal-not-reached"
    assert [str(s) for s in plan.steps] == ["(pick red)", "(place red rack)"]  # the predicted set was reached
    assert "does not reach the goal" in plan.reason


CLEAR_AND_PUSH = [Step("pick", ("yellow",)), Step("place", ("yellow", "table")), Step("pick", ("blue",)),
                  Step("place", ("blue", "table")), Step("pick", ("hook",)), Step("push", ("cyan", "hook", "rack"))]


def test_a_plan_whose_final_scene_misses_the_goal_is_not_solved(model):
    """The domain's pull has no symbolic effect, so pulling cyan back out from under the rack
    still validates; in the verified final scene (seed 0) the classifiers see it is not under."""
    import dataclasses

    from tamp.lang import parse_formula

    problem = dataclasses.replace(load("task2-table-then-under.pddl"), goal=parse_formula("(under cyan rack)"))
    pushed = Run(problem, "text2motion", model, 0, 60).finish(list(CLEAR_AND_PUSH))
    assert pushed.solved, pushed.reason
    steps = [*CLEAR_AND_PUSH, Step("pull", ("cyan", "hook"))]
    assert tamp.validate(problem, Plan(steps, "x", True, "solved")).valid  # symbolically the goal still holds
    plan = Run(problem, "text2motion", model, 0, 60).finish(list(steps))
    assert not plan.solved and plan.status == "goal-not-reached"
    assert "verified final scene" in plan.reason
