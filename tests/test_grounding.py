"""Grounding: typed bindings, static pruning, relaxed reachability, DNF goals."""

from __future__ import annotations

import tamp
from tamp.grounding import bits, ground, static_predicates
from conftest import DATA

GRIPPER_LIKE = """
(define (domain rooms)
  (:requirements :strips :negative-preconditions :disjunctive-preconditions :equality)
  (:predicates (room ?r) (ball ?b) (at ?b ?r) (at-robby ?r) (broken ?r) (lit ?r))
  (:action move :parameters (?from ?to)
    :precondition (and (room ?from) (room ?to) (not (= ?from ?to)) (at-robby ?from) (not (broken ?to)))
    :effect (and (at-robby ?to) (not (at-robby ?from))))
  (:action light :parameters (?r)
    :precondition (and (room ?r) (or (at-robby ?r) (lit ?r)))
    :effect (lit ?r)))
"""


def problem(goal: str, extra_init: str = ""):
    d = tamp.load_domain(GRIPPER_LIKE)
    text = f"""(define (problem p) (:domain rooms) (:objects a b c x)
      (:init (room a) (room b) (room c) (ball x) (at-robby a) (broken c) {extra_init}) (:goal {goal}))"""
    return tamp.load_problem(text, d)


def test_static_predicates_are_decided_during_grounding():
    p = problem("(at-robby b)")
    assert static_predicates(p) == {"room", "ball", "at", "broken"}
    task = ground(p)
    # move only between distinct rooms, never into the broken room c, never from x
    moves = sorted(str(op) for op in task.ops if op.name == "move")
    assert moves == ["(move a b)", "(move b a)"]
    assert all("room" != f[0] for f in task.facts)


def test_relaxed_reachability_prunes_facts_and_operators():
    task = ground(problem("(at-robby b)"))
    assert ("at-robby", "c") not in task.fact_index
    assert not any(op.args == ("c",) for op in task.ops if op.name == "light")


def test_disjunctive_precondition_splits_into_operators():
    task = ground(problem("(lit b)"))
    lights_b = [op for op in task.ops if str(op) == "(light b)"]
    assert len(lights_b) == 2  # (at-robby b) or (lit b)


def test_goal_in_disjunctive_normal_form():
    p = problem("(or (and (lit a) (lit b)) (at-robby b) (not (at-robby a)))")
    task = ground(p)
    assert len(task.goals) == 3
    shapes = sorted((len(g.pos), len(g.neg)) for g in task.goals)
    assert shapes == [(0, 1), (1, 0), (2, 0)]


def test_unreachable_goal_is_detected_before_search():
    task = ground(problem("(at-robby c)"))
    assert task.goals == []
    assert "(at-robby c) can never be achieved" in task.unreachable
    plan = tamp.plan(problem("(at-robby c)"))
    assert not plan.solved and plan.status == "unreachable"


def test_statically_false_goal():
    task = ground(problem("(room x)"))
    assert task.unreachable and "contradicts the static facts" in task.unreachable


def test_conditional_and_universal_effects_are_grounded():
    d = tamp.load_domain(DATA / "adl" / "briefcase.pddl")
    p = tamp.load_problem(DATA / "adl" / "briefcase-p1.pddl", d)
    task = ground(p)
    move = next(op for op in task.ops if str(op) == "(move home office)")
    assert len(move.conditional) == 2  # one per portable item (bag is not a portable)
    toggle = [op for op in task.ops if op.name == "toggle-lock"]
    assert toggle and all(op.conditional for op in toggle)
    # states are integer bitsets over the reachable facts
    assert {task.facts[i] for i in bits(task.init)} >= {("at-bag", "home"), ("at", "book", "home")}


def test_grounding_is_deterministic_across_processes(shared):
    import subprocess
    import sys

    # The whole grounded task: every fact in order, the initial state, every operator with its
    # preconditions, effects and conditional effects (fact indices and masks), and the goals.
    code = (
        "import hashlib, tamp;from tamp.grounding import ground;"
        f"d=tamp.load_domain(r'{shared}/depot/domain.pddl');"
        f"t=ground(tamp.load_problem(r'{shared}/depot/instance-2.pddl',d));"
        "dump=repr((t.name, t.facts, t.init, t.ops, t.goals, t.unreachable));"
        "print(len(t.facts), len(t.ops), len(dump), hashlib.sha256(dump.encode()).hexdigest())"
    )
    outs = []
    for seed in ("1", "2", "3"):
        run = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, env={"PYTHONHASHSEED": seed})
        assert run.returncode == 0, run.stderr
        outs.append(run.stdout)
    facts, ops, _, _ = outs[0].split()
    assert int(facts) > 50 and int(ops) > 50  # a real task, not an empty one
    assert len(set(outs)) == 1, outs
