"""The one verdict (tamp.verify.verdict): each check catches what it names, and every search
planner calls a plan solved only when the verdict accepts it. (The LLM planners' exit paths
are covered in tests/llm/planners/test_planners.py, whose honesty check applies the verdict.)"""

from __future__ import annotations

import dataclasses
from pathlib import Path

import pytest

import tamp
from tamp.verify.replay import scene_data
from tamp.verify.verdict import Verdict, check, judge

TABLEENV = Path(__file__).resolve().parents[1] / "domains" / "tableenv"


def load(task: str = "task5-two-to-rack.pddl"):
    return tamp.load_problem(TABLEENV / "problems" / task, tamp.load_domain(TABLEENV / "domain.pddl"), seed=0)


@pytest.fixture(scope="module")
def solved():
    problem = load()
    return problem, tamp.plan(problem, "bfs", seed=0)


@pytest.mark.parametrize("planner", ["bfs", "gbfs", "astar"])
def test_search_planners_return_solved_only_what_the_verdict_accepts(planner):
    problem = load()
    plan = tamp.plan(problem, planner, seed=0)
    assert plan.solved and check(problem, plan).success
    assert tamp.validate(problem, plan).valid


def test_each_check_names_what_failed(solved):
    problem, plan = solved
    assert check(problem, plan) == judge(problem, plan) and judge(problem, plan).verdict is Verdict.SUCCESS
    assert judge(problem, dataclasses.replace(plan, solved=False)).verdict is Verdict.UNSOLVED
    no_geometry = dataclasses.replace(plan, geometry=None)
    assert check(problem, no_geometry).verdict is Verdict.UNVERIFIED
    short = dataclasses.replace(plan, steps=plan.steps[:2], geometry=None)
    missed = check(problem, short)
    assert missed.verdict is Verdict.GOAL_MISSED and missed.symbolic and 0.0 < missed.completion < 1.0
    wrong = dataclasses.replace(plan, steps=[tamp.Step("place", ("red", "rack"))], geometry=None)
    assert check(problem, wrong).verdict is Verdict.INAPPLICABLE


def test_a_final_scene_without_the_goal_is_no_success(solved):
    """The steps validate and carry geometry for themselves, but the recorded final scene is
    the initial one: the classifiers find the goal unmet there."""
    problem, plan = solved
    geometry = dict(plan.geometry)
    geometry["final_scene"] = scene_data(problem.initial_scene, plan.geometry["final_scene"]["fingers"])
    staged = dataclasses.replace(plan, geometry=geometry)
    judgement = check(problem, staged)
    assert judgement.verdict is Verdict.SCENE_GOAL_MISSED and not judgement.success and judgement.reason
