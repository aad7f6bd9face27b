"""The instruction benchmark files: every row parses, checks and grounds against its scene.

The full check that bfs with geometric verification achieves every goal is
``python benchmarks/instructions.py`` (a few minutes); this is the fast part of it.
"""

from __future__ import annotations

import re
from pathlib import Path

import pytest
from conftest import load_benchmark

import tamp
from tamp.compare.runner import goal_scores
from tamp.compare.suite import Family, check_suite, read_suite
from tamp.model import Atom

ROOT = Path(__file__).resolve().parents[2]
SUITES = {name: ROOT / "domains" / name / "eval" / "instructions.tsv" for name in ("tableenv", "blocks")}


@pytest.fixture(scope="module", params=sorted(SUITES))
def checked(request):
    suite = read_suite(SUITES[request.param])
    return suite, check_suite(suite, seed=0)


def test_every_row_grounds_and_is_not_already_done(checked):
    suite, problems = checked
    for row in suite.rows:
        problem = problems[row.id]
        assert problem.instruction == row.instruction and str(problem.goal) == str(tamp.parse_formula(row.goal))
        task = tamp.ground(problem)
        assert task.ops, row.id
        init = {(a.predicate, *a.args) for a in problem.init}
        assert not goal_scores(problem, init)[0], f"{row.id}: the goal already holds in the initial state"
        if NEGATIVE.search(row.instruction):  # "leave the others where they are": their current facts
            kept = [p for p in getattr(problem.goal, "parts", [problem.goal]) if isinstance(p, Atom) and (p.predicate, *p.args) in init]
            assert kept, f"{row.id}: a negative instruction whose goal keeps no current fact"


NEGATIVE = re.compile(r"where (they|it) (are|is)|leave the|nothing else|anything else", re.I)


def test_families_sizes_and_constructs():
    suites = {name: read_suite(path) for name, path in SUITES.items()}
    rows = [row for s in suites.values() for row in s.rows]
    assert len(rows) >= 100
    for name, suite in suites.items():
        counts = suite.family_counts()
        assert all(counts[f] >= 5 for f in Family), (name, counts)
    goals = " ".join(r.goal for r in rows)
    assert "(forall" in goals and "(exists (?a ?b" in goals  # "every", "any two"
    assert len([r for r in rows if NEGATIVE.search(r.instruction)]) >= 6
    instructions = [r.instruction.lower() for r in rows]
    assert len(set(zip(instructions, (r.scene for r in rows)))) == len(rows)  # no repeated row


@pytest.mark.parametrize(("row_id", "goal_set", "expected"), [
    ("te-n5", {("on", "cyan", "rack")}, True),  # "Put the turquoise box on the rack."
    ("te-n5", {("on", "cyan", "rack"), ("on", "red", "rack")}, True),  # more than asked, nothing forbidden
    ("te-n5", {("on", "blue", "rack")}, False),
    ("te-f7", {("on", "red", "rack")}, True),  # "Leave the others where they are": they stay
    ("te-f7", {("on", "red", "rack"), ("on", "green", "rack")}, False),  # ... and green moved
    ("te-v8", {("on", "yellow", "table"), ("on", "blue", "table")}, True),  # "Empty the rack."
])  # fmt: skip
def test_goal_translation_labels_a_set_by_planning_to_it(row_id, goal_set, expected):
    suite = read_suite(SUITES["tableenv"])
    problems = check_suite(suite, seed=0)
    ok, length = load_benchmark("goal_translation").right(problems[row_id], frozenset(goal_set), time_limit=20.0)
    assert ok is expected
    assert length > 0
