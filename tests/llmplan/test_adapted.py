"""Every LLM planner solves TableEnv tasks with the shipped adapter (``domains/tableenv/llm/adapter``).

The answers replay from ``data/adapted.json``, recorded from the real local model with the
adapter in float32 (``python tests/llmplan/test_adapted.py record``). The replay key holds
the model id, which names the adapter's weights by hash: a retrained adapter misses every
answer and the tests fail until it is recorded again. One live test plans with the real
adapted model itself.
"""

from __future__ import annotations

import sys
from pathlib import Path

import pytest

import tamp
from tamp.llm.replay import ReplayModel

ROOT = Path(__file__).resolve().parents[2]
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
    for kind in ("malformed", "unknown-skill", "unknown-predicate", "unknown-object", "wrong-arity", "wrong-type"):
        assert llm["rejected_by_kind"].get(kind, 0) == 0


@pytest.fixture(scope="module")
def replay():
    assert REPLAY.exists(), "record the adapted answers: python tests/llmplan/test_adapted.py record"
    return ReplayModel(None, REPLAY, mode="replay")


def test_the_replay_was_recorded_with_the_shipped_adapter(replay):
    from tamp.llm.local import adapter_sha

    assert replay.adapter and replay.adapter.endswith(adapter_sha(ADAPTER)[:12]), "re-record: the adapter changed"


@pytest.mark.parametrize("task", TASKS)
@pytest.mark.parametrize("planner", PLANNERS)
def test_adapted_planner_solves(replay, planner, task):
    problem = load(task)
    plan = tamp.plan(problem, planner, backend=replay, seed=0, time_limit=120)
    check_solved(problem, plan)


def test_live_adapted_llmp():
    """The real adapted model, loaded by name as a user's run loads it."""
    problem = load("task5-two-to-rack.pddl", seed=3)
    plan = tamp.plan(problem, "llmp", seed=3, time_limit=120)
    check_solved(problem, plan)
    assert Path(plan.stats["llm"]["adapter"]) == ADAPTER.resolve()


def record() -> None:
    from tamp.llm.factory import make_backend

    if REPLAY.exists():
        REPLAY.unlink()  # only this adapter's answers
    model = ReplayModel(make_backend("local", dtype="float32", adapter=str(ADAPTER)), REPLAY, mode="record")
    for task in TASKS:
        for planner in PLANNERS:
            plan = tamp.plan(load(task), planner, backend=model, seed=0, time_limit=120)
            print(task, planner, plan.status, plan.reason[:160], [str(s) for s in plan.steps])


if __name__ == "__main__" and sys.argv[1:] == ["record"]:
    record()
