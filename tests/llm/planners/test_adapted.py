"""Every LLM planner solves TableEnv tasks with the shipped adapter (``domains/tableenv/llm/adapter``).

The answers replay from ``data/adapted.json``, recorded from the real local model with the
adapter in float32 (``python tests/llm/planners/test_adapted.py record``). The replay key holds
the model id, which names the adapter's weights by hash: a retrained adapter misses every
answer and the tests fail until it is recorded again. One live test plans with the real
adapted model itself.
"""

from __future__ import annotations

import sys
from pathlib import Path

import pytest

import tamp
from tamp.llm.backends.replay import ReplayModel

ROOT = Path(__file__).resolve().parents[3]
TABLEENV = ROOT / "domains" / "tableenv"
ADAPTER = TABLEENV / "llm" / "adapter"
REPLAY = Path(__file__).resolve().parent / "data" / "adapted.json"
PLANNERS = ("saycan", "text2motion", "hierarchical", "llmp")
TASKS = ("task1-all-on-rack.pddl", "task4-out-of-reach.pddl")  # pick-and-place, and the hook plan


def load(task: str, seed: int = 0):
    return tamp.load_problem(TABLEENV / "problems" / task, tamp.load_domain(TABLEENV / "domain.pddl"), seed=seed)


def check_solved(problem, plan) -> None:
    from tamp.verify.context import GeometryContext
    from tamp.verify.verifier import verify

    assert plan.solved, plan.reason
    assert tamp.validate(problem, plan).valid
    assert plan.geometry is not None and len(plan.geometry["steps"]) == len(plan)
    assert verify(GeometryContext(problem.initial_scene, seed=1), problem.initial_scene, plan.steps).ok
    llm = plan.stats["llm"]
    assert llm["adapter"] and llm["errors"] == []
    if "lexical" in llm and "goal_normalize" not in llm:  # llmp, with the domain's own adapter: sum
        assert llm["normalize"] == "sum" and llm["lexical"] > 0
    for kind in ("malformed", "unknown-skill", "unknown-predicate", "unknown-object", "wrong-arity", "wrong-type"):
        assert llm["rejected_by_kind"].get(kind, 0) == 0


@pytest.fixture(scope="module")
def replay():
    assert REPLAY.exists(), "record the adapted answers: python tests/llm/planners/test_adapted.py record"
    return ReplayModel(None, REPLAY, mode="replay")


def test_the_replay_was_recorded_with_the_shipped_adapter(replay):
    from tamp.llm.adapters import adapter_sha

    assert replay.adapter and replay.adapter.endswith(adapter_sha(ADAPTER)[:12]), "re-record: the adapter changed"


@pytest.mark.parametrize("task", TASKS)
@pytest.mark.parametrize("planner", PLANNERS)
def test_adapted_planner_solves(replay, planner, task):
    problem = load(task)
    plan = tamp.plan(problem, planner, backend=replay, seed=0, time_limit=120)
    check_solved(problem, plan)


SHOOTING_CASES = (  # (task, given goal sets or None, whether shooting may answer)
    ("task1-all-on-rack.pddl", None, True),
    ("task1-all-on-rack.pddl", "[['under(red, rack)']]", False),  # no whole plan for "all on the rack" ends there
)


@pytest.mark.parametrize("task, goals, shot", SHOOTING_CASES)
def test_text2motion_shoots_first_and_takes_only_a_plan_that_reaches_the_predicted_set(replay, task, goals, shot):
    """Text2Motion's hybrid: a whole plan from the LLM is the answer only when it verifies and
    ends where the first predicted set holds; otherwise the search plans to that set."""
    problem = load(task)
    plan = tamp.plan(problem, "text2motion", backend=replay, seed=0, time_limit=120, goals=goals)
    details = plan.stats["llm"].details
    assert details["shooting"] == "first"
    assert (details.get("ended_at") == "shooting") == shot, details.get("ended_at")
    if shot:
        check_solved(problem, plan)
    else:  # the model's best whole plan (hierarchical's answer) is feasible, but misses the given set
        whole = tamp.plan(problem, "hierarchical", backend=replay, seed=0, time_limit=120)
        check_solved(problem, whole)
        assert [str(s) for s in plan.steps] != [str(s) for s in whole.steps]


def test_live_adapted_llmp():
    """The real adapted model, loaded by name as a user's run loads it."""
    problem = load("task5-two-to-rack.pddl", seed=3)
    plan = tamp.plan(problem, "llmp", seed=3, time_limit=120)
    check_solved(problem, plan)
    assert Path(plan.stats["llm"]["adapter"]) == ADAPTER.resolve()


@pytest.mark.parametrize("planner", ("llmp", "text2motion"))
def test_live_atoms_written_out_are_required_and_those_after_not_kept_false(planner):
    """A structured instruction (the suite's te-s9): every predicted set holds on(green,
    rack) and none on(red, rack), and the plan keeps red off the rack (the formal goal says
    so; the planner reads only the instruction)."""
    import dataclasses

    from tamp.lang import parse_formula

    problem = dataclasses.replace(load("task1-all-on-rack.pddl"), instruction="on(green, rack) and not on(red, rack)",
                                  goal=parse_formula("(and (on green rack) (not (on red rack)))"))  # fmt: skip
    plan = tamp.plan(problem, planner, seed=0, time_limit=120)
    check_solved(problem, plan)
    details = plan.stats["llm"].details
    assert details["forbidden"] == ["on(red, rack)"]
    assert all("on(green, rack)" in s and "on(red, rack)" not in s for s in details["predicted_goals"])


def test_live_counts_and_listed_objects_are_in_every_predicted_set():
    """"all three boxes" and "the red and the green box": every set llmp predicts mentions three
    boxes, or red and green (the model alone leaves one out of its first set in each), and
    the counted instruction is planned to task 1's own goal, every box on the rack."""
    import dataclasses

    problem = load("task1-all-on-rack.pddl")
    counted = dataclasses.replace(problem, instruction="Put all three boxes on the rack.")
    plan = tamp.plan(counted, "llmp", seed=0, time_limit=120)
    check_solved(counted, plan)
    for goal_set in plan.stats["llm"].details["predicted_goals"]:
        assert all(box in " ".join(goal_set) for box in ("red", "green", "blue")), goal_set
    listed = dataclasses.replace(problem, instruction="Put the red and the green box on the rack, and push the blue "
                                                      "box under it.")  # fmt: skip
    plan = tamp.plan(listed, "llmp", seed=0, time_limit=120)
    for goal_set in plan.stats["llm"].details["predicted_goals"]:
        mentioned = " ".join(goal_set)
        assert "red" in mentioned and "green" in mentioned, goal_set


def record() -> None:
    from tamp.llm.backends.factory import make_backend

    if REPLAY.exists():
        REPLAY.unlink()  # only this adapter's answers
    model = ReplayModel(make_backend("local", dtype="float32", adapter=str(ADAPTER)), REPLAY, mode="record")
    for task in TASKS:
        for planner in PLANNERS:
            plan = tamp.plan(load(task), planner, backend=model, seed=0, time_limit=120)
            print(task, planner, plan.status, plan.reason[:160], [str(s) for s in plan.steps])
    for task, goals, _ in SHOOTING_CASES:
        plan = tamp.plan(load(task), "text2motion", backend=model, seed=0, time_limit=120, goals=goals)
        print(task, goals, plan.status, plan.stats["llm"].details.get("ended_at"), [str(s) for s in plan.steps])


if __name__ == "__main__" and sys.argv[1:] == ["record"]:
    record()
