"""Text2Motion's search with the real local model (no adapter, float32, given goal sets)."""

from __future__ import annotations

from pathlib import Path

import pytest

import tamp

TABLEENV = Path(__file__).resolve().parents[2] / "domains" / "tableenv"


@pytest.fixture(scope="module")
def model():
    from tamp.llm.factory import make_backend

    return make_backend("local", dtype="float32", adapter="none")


def test_a_node_whose_top_k_are_all_infeasible_widens_instead_of_ending(model):
    """Task 4, k = 1: the model's first choices (pick red, pick blue) are out of reach; the
    search goes down the ranking to the first feasible skill instead of stopping at step 1."""
    problem = tamp.load_problem(TABLEENV / "problems" / "task4-out-of-reach.pddl",
                                tamp.load_domain(TABLEENV / "domain.pddl"), seed=0)  # fmt: skip
    plan = tamp.plan(problem, "text2motion", backend=model, seed=0, goals="[['on(red, rack)']]", top_k=1, beam=1,
                     max_steps=2, time_limit=120, adapter=False, shooting="none")  # fmt: skip
    first = [r for r in plan.stats["llm"].rejections if r["where"] == "step 1: geometry"]
    assert [r["text"] for r in first] == ["pick(red)", "pick(blue)"]  # the top-1 choice and the next were infeasible
    assert [str(s) for s in plan.steps][:1] == ["(pick hook)"]
    assert "no feasible proposal" not in plan.reason
