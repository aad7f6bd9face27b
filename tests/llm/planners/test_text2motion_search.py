"""Text2Motion's search with the real local model (no adapter, float32, given goal sets)."""

from __future__ import annotations

import dataclasses
from pathlib import Path

import pytest

import tamp
from tamp.lang import parse_formula

TABLEENV = Path(__file__).resolve().parents[3] / "domains" / "tableenv"


@pytest.fixture(scope="module")
def model():
    from tamp.llm.backends.factory import make_backend

    return make_backend("local", dtype="float32", adapter="none")


def test_a_node_whose_top_k_are_all_infeasible_widens_instead_of_ending(model):
    """Task 4, k = 1, no pruning (in 2 steps, the budget would skip pick(blue)): the model's
    first choices (pick red, pick blue) are out of reach; the search goes down the ranking
    to the first feasible skill instead of stopping at step 1."""
    problem = tamp.load_problem(TABLEENV / "problems" / "task4-out-of-reach.pddl",
                                tamp.load_domain(TABLEENV / "domain.pddl"), seed=0)  # fmt: skip
    plan = tamp.plan(problem, "text2motion", backend=model, seed=0, goals="[['on(red, rack)']]", top_k=1, beam=1,
                     max_steps=2, time_limit=120, adapter=False, shooting="none", prune="none")  # fmt: skip
    first = [r for r in plan.stats["llm"].rejections if r["where"] == "step 1: geometry"]
    assert [r["text"] for r in first] == ["pick(red)", "pick(blue)"]  # the top-1 choice and the next were infeasible
    assert [str(s) for s in plan.steps][:1] == ["(pick hook)"]
    assert "no feasible proposal" not in plan.reason


def test_a_greedy_search_that_misses_the_set_is_run_again_wider(model):
    """``retry_beam``: task 2, "under(cyan, rack)" in 4 steps, without pruning. The greedy
    search (beam 1) spends them on picks and places; the retry, keeping 3 nodes a depth, finds pick(hook),
    push(cyan, hook, rack), verified. A search that reaches the set is not run again."""
    problem = tamp.load_problem(TABLEENV / "problems" / "task2-table-then-under.pddl",
                                tamp.load_domain(TABLEENV / "domain.pddl"), seed=0)  # fmt: skip
    problem = dataclasses.replace(problem, goal=parse_formula("(under cyan rack)"))  # solved = verified + this goal
    common = dict(backend=model, seed=0, goals="[['under(cyan, rack)']]", top_k=3, beam=1, max_steps=4,
                  time_limit=120, adapter=False, shooting="none", prune="none")  # fmt: skip
    greedy = tamp.plan(problem, "text2motion", **common)
    assert not greedy.solved and "(push cyan hook rack)" not in [str(s) for s in greedy.steps]
    wider = tamp.plan(problem, "text2motion", retry_beam=3, **common)
    assert wider.solved and [str(s) for s in wider.steps] == ["(pick hook)", "(push cyan hook rack)"]
    assert wider.stats["llm"].details["ended_at"] == "retry" and wider.stats["llm"].details["retry_beam"] == 3
    easy = tamp.plan(problem, "text2motion", retry_beam=3, **{**common, "goals": "[['inhand(hook)']]"})
    assert [str(s) for s in easy.steps] == ["(pick hook)"] and "retry_beam" not in easy.stats["llm"].details


def test_pruning_keeps_the_greedy_search_to_steps_that_can_still_reach_the_set(model):
    """The same 4-step task with the default pruning (``prune="budget"``): proposals after
    which under(cyan, rack) is further than the steps left, or that undo the path, are
    skipped unverified, so the greedy search itself finds pick(hook), push(cyan, hook, rack)."""
    problem = tamp.load_problem(TABLEENV / "problems" / "task2-table-then-under.pddl",
                                tamp.load_domain(TABLEENV / "domain.pddl"), seed=0)  # fmt: skip
    problem = dataclasses.replace(problem, goal=parse_formula("(under cyan rack)"))
    common = dict(backend=model, seed=0, goals="[['under(cyan, rack)']]", top_k=3, beam=1, max_steps=4,
                  time_limit=120, adapter=False, shooting="none")  # fmt: skip
    pruned = tamp.plan(problem, "text2motion", **common)
    details = pruned.stats["llm"].details
    assert pruned.solved and "(push cyan hook rack)" in [str(s) for s in pruned.steps]
    assert details["prune"] == "budget" and sum(details["pruned"].values()) > 0
    plain = tamp.plan(problem, "text2motion", prune="none", **common)
    assert not plain.solved and plain.stats["llm"].details["pruned"] == {"undo": 0, "dead-end": 0, "budget": 0}
