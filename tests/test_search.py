"""Search: BFS optimality against the IPC baseline, heuristic search, limits, enumeration."""

from __future__ import annotations

import pytest

import tamp
from tamp.grounding import ground
from tamp.search import astar, bfs, gbfs
from tamp.search.heuristics import HEURISTICS
from conftest import DATA, ROOT, baseline_lengths

OPTIMAL = baseline_lengths()


def load(shared, name):
    family, stem = name.split("/")
    d = tamp.load_domain(shared / family / "domain.pddl")
    return tamp.load_problem(shared / family / f"{stem}.pddl", d)


def test_baseline_table_is_read():
    assert OPTIMAL["blocks/probBLOCKS-8-0"] == 18 and OPTIMAL["depot/instance-2"] == 15 and len(OPTIMAL) == 14


@pytest.mark.parametrize("name", sorted(OPTIMAL))
def test_bfs_finds_optimal_plans(shared, name):
    problem = load(shared, name)
    plan = tamp.plan(problem, "bfs")
    assert plan.solved, plan.reason
    assert len(plan) == OPTIMAL[name]
    assert tamp.validate(problem, plan).valid
    stats = plan.stats
    assert stats["expanded"] > 0 and stats["generated"] >= stats["expanded"] and stats["peak_memory_bytes"] > 0


def test_bfs_on_blocks_8_stays_small(shared):
    plan = tamp.plan(load(shared, "blocks/probBLOCKS-8-1"), "bfs")
    assert len(plan) == 20
    assert plan.stats["peak_memory_bytes"] < 1 << 30


@pytest.mark.parametrize("planner,heuristic", [("gbfs", "hff"), ("gbfs", "hadd"), ("astar", "hmax"), ("astar", "hff")])
@pytest.mark.parametrize("name", ["blocks/probBLOCKS-6-2", "gripper/prob03", "depot/instance-2"])
def test_heuristic_search_solves_and_validates(shared, planner, heuristic, name):
    problem = load(shared, name)
    plan = tamp.plan(problem, planner, heuristic=heuristic)
    assert plan.solved and tamp.validate(problem, plan).valid
    if (planner, heuristic) == ("astar", "hmax"):
        assert len(plan) == OPTIMAL[name]  # admissible: optimal
    assert len(plan) >= OPTIMAL[name]


def test_heuristic_values_on_the_initial_state(shared):
    task = ground(load(shared, "blocks/probBLOCKS-4-0"))
    values = {name: HEURISTICS.get(name)(task)(task.init) for name in ("hmax", "hadd", "hff", "blind")}
    assert values["blind"] == 1.0
    assert 0 < values["hmax"] <= 6 <= values["hadd"]  # optimal is 6; hmax is admissible
    assert values["hmax"] <= values["hff"] <= values["hadd"]


def test_gbfs_solves_large_problems_bfs_cannot(shared):
    for name in ["gripper/prob07", "depot/instance-3"]:
        problem = load(shared, name)
        plan = tamp.plan(problem, "gbfs")
        assert plan.solved and tamp.validate(problem, plan).valid


def test_same_plan_every_run(shared):
    problem = load(shared, "depot/instance-2")
    for planner in ("bfs", "gbfs", "astar"):
        plans = {tuple(map(str, tamp.plan(problem, planner, seed=s).steps)) for s in (0, 1, 0)}
        assert len(plans) == 1


def test_node_and_time_limits(shared):
    task = ground(load(shared, "blocks/probBLOCKS-8-0"))
    result = bfs(task, node_limit=1000)
    assert result.status == "node-limit" and "after" in result.reason
    result = bfs(task, time_limit=0.0)
    assert result.status == "time-limit"
    result = gbfs(task, node_limit=5)
    assert result.status == "node-limit"
    plan = tamp.plan(load(shared, "blocks/probBLOCKS-8-0"), "astar", heuristic="blind", time_limit=0.2)
    assert not plan.solved and plan.status == "time-limit" and "0.2 s" in plan.reason


EXHAUST = """
(define (problem trapped) (:domain rooms) (:objects a b c)
  (:init (link a b) (link b a) (at a) (door c)) (:goal (at c)))
"""
ROOMS = """
(define (domain rooms) (:requirements :strips :negative-preconditions)
  (:predicates (link ?x ?y) (at ?x) (door ?x) (open ?x))
  (:action go :parameters (?x ?y) :precondition (and (at ?x) (link ?x ?y)) :effect (and (at ?y) (not (at ?x))))
  (:action jump :parameters (?y) :precondition (and (door ?y) (open ?y)) :effect (at ?y))
  (:action shut :parameters (?y) :precondition (and (door ?y) (not (open ?y))) :effect (open ?y))
  (:action lock :parameters (?y) :precondition (and (door ?y) (open ?y) (at ?y)) :effect (not (open ?y))))
"""


def test_exhausted_space_is_reported():
    d = tamp.load_domain(ROOMS.replace("(open ?y))\n  (:action lock", "(not (door ?y)))\n  (:action lock"))
    p = tamp.load_problem(EXHAUST, d)
    for planner in ("bfs", "gbfs", "astar"):
        plan = tamp.plan(p, planner)
        assert not plan.solved, planner
        assert plan.status in ("exhausted", "unreachable"), planner


def test_negative_preconditions_in_vectorised_bfs():
    d = tamp.load_domain(ROOMS)
    p = tamp.load_problem(EXHAUST, d)
    plan = tamp.plan(p, "bfs")
    assert [str(s) for s in plan.steps] == ["(shut c)", "(jump c)"]
    assert tamp.validate(p, plan).valid


def test_conditional_effects_in_all_searches():
    d = tamp.load_domain(DATA / "adl" / "briefcase.pddl")
    p = tamp.load_problem(DATA / "adl" / "briefcase-p1.pddl", d)
    for planner in ("bfs", "gbfs", "astar"):
        plan = tamp.plan(p, planner)
        assert plan.solved and tamp.validate(p, plan).valid, planner
    assert len(tamp.plan(p, "bfs")) == 7


def _exhaustive(task, limit, allow_loops):
    """All plans up to ``limit`` steps that end at their first goal state, by plain DFS."""
    found = []

    def dfs(state, path, on_path):
        if task.is_goal(state):
            found.append(tuple(path))
            return
        if len(path) == limit:
            return
        for op, succ in task.successors(state):
            if allow_loops or succ not in on_path:
                dfs(succ, path + [op], on_path | {succ})

    dfs(task.init, [], {task.init})
    return found


@pytest.mark.parametrize("name,limit,allow_loops", [("stack3", 10, True), ("stack4", 12, False), ("stack5", 12, False)])
def test_plan_enumeration_matches_exhaustive_search(name, limit, allow_loops):
    d = tamp.load_domain(ROOT / "domains" / "blocks" / "domain.pddl")
    p = tamp.load_problem(ROOT / "domains" / "blocks" / "problems" / f"{name}.pddl", d)
    task = ground(p)
    plans = [tuple(map(str, steps)) for steps in tamp.enumerate_plans(p, max_length=limit, allow_loops=allow_loops)]
    expected = {tuple(str(task.ops[i]) for i in ops) for ops in _exhaustive(task, limit, allow_loops)}
    assert len(plans) == len(set(plans)) == len(expected) > 1
    assert set(plans) == expected
    lengths = [len(x) for x in plans]
    assert lengths == sorted(lengths) and lengths[0] == len(tamp.plan(p))
    for steps in plans[:50]:
        assert tamp.validate(p, "\n".join(steps)).valid


def test_enumeration_matches_exhaustive_count_on_a_tiny_problem():
    # two independent switches: the shortest plans are exactly the 2 orders
    d = tamp.load_domain("(define (domain s) (:predicates (on ?x)) (:action flip :parameters (?x) :precondition (not (on ?x)) :effect (on ?x)))")
    p = tamp.load_problem("(define (problem p) (:domain s) (:objects a b) (:init) (:goal (and (on a) (on b))))", d)
    plans = [tuple(map(str, s)) for s in tamp.enumerate_plans(p)]
    assert plans == [("(flip a)", "(flip b)"), ("(flip b)", "(flip a)")]


def test_planner_registry_and_options(shared):
    assert {"bfs", "gbfs", "astar"} <= set(tamp.PLANNERS.names())
    problem = load(shared, "blocks/probBLOCKS-4-0")
    with pytest.raises(tamp.TampError, match="unknown planner 'nope'"):
        tamp.plan(problem, "nope")
    with pytest.raises(tamp.TampError, match="unknown option colour"):
        tamp.plan(problem, "bfs", colour="red")
    with pytest.raises(tamp.TampError, match="unknown heuristic"):
        tamp.plan(problem, "gbfs", heuristic="hzz")

    @tamp.register_planner("first-applicable-test")
    def first(problem, seed=None):
        plan = tamp.plan(problem, "gbfs")
        plan.planner = "first-applicable-test"
        return plan

    assert tamp.plan(problem, "first-applicable-test").planner == "first-applicable-test"


def test_empty_plan_when_goal_holds_initially():
    d = tamp.load_domain(ROOT / "domains" / "blocks" / "domain.pddl")
    p = tamp.load_problem("(define (problem z) (:domain blocks) (:objects a - block) (:init (ontable a) (clear a) (handempty)) (:goal (ontable a)))", d)
    for planner in ("bfs", "gbfs", "astar"):
        plan = tamp.plan(p, planner)
        assert plan.solved and len(plan) == 0


def test_state_set_stays_exact_when_hashes_collide(shared, monkeypatch):
    """Blocks 7 needs two words per state; hashing only the first word forces collisions."""
    import numpy as np

    from tamp.search import vector

    task = ground(load(shared, "blocks/probBLOCKS-7-0"))
    reference = bfs(task)
    assert vector.VectorTask(task).words == 2
    monkeypatch.setattr(vector, "row_hash", lambda rows: rows[:, 0].copy())
    weak = bfs(task)
    assert len(weak.ops) == len(reference.ops) == 20
    assert weak.stats.expanded == reference.stats.expanded and weak.stats.generated == reference.stats.generated

    rows = np.array([[1, 0], [1, 1], [1, 0], [2, 5], [1, 1]], dtype=np.uint64)
    seen = vector.StateSet(2)
    assert list(seen.insert_new(rows)) == [0, 1, 3]
    assert list(seen.insert_new(np.array([[1, 2], [1, 1], [2, 5], [1, 2]], dtype=np.uint64))) == [0]
    assert len(seen) == 4
