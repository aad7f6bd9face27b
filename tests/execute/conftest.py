"""Execution fixtures: TableEnv and blocks tasks planned once per session, and a plan run skill by skill."""

from __future__ import annotations

from dataclasses import dataclass, field
from pathlib import Path

import pytest

import tamp
from tamp.execute.interfaces import Hooks, SkillRun

ROOT = Path(__file__).resolve().parents[2]
TABLEENV = ROOT / "domains" / "tableenv"
BLOCKS = ROOT / "domains" / "blocks"


@dataclass
class Planned:
    problem: tamp.Problem
    plan: tamp.Plan

    def motion(self, skill: str) -> tuple[int, tamp.Step, dict]:
        """(index, step, motion record) of the plan's first ``skill`` step."""
        i = next(i for i, s in enumerate(self.plan.steps) if s.skill == skill)
        return i, self.plan.steps[i], self.plan.geometry["steps"][i]


def _planner(family: Path):
    """``get(task)``: the family's task (seed 0) and its bfs plan, planned once."""
    cache: dict[str, Planned] = {}

    def get(task: str) -> Planned:
        if task not in cache:
            problem = tamp.load_problem(family / "problems" / f"{task}.pddl", family / "domain.pddl", seed=0)
            plan = tamp.plan(problem, planner="bfs", seed=0)
            assert plan.solved, plan.reason
            cache[task] = Planned(problem, plan)
        return cache[task]

    return get


@pytest.fixture(scope="session")
def tableenv():
    """``tableenv(task)``: a TableEnv task and its plan."""
    return _planner(TABLEENV)


@pytest.fixture(scope="session")
def blocks():
    """``blocks(task)``: a blocks-world task and its plan."""
    return _planner(BLOCKS)


@dataclass
class Execution:
    runs: list[SkillRun] = field(default_factory=list)

    @property
    def ok(self) -> bool:
        return all(r.ok for r in self.runs)


def run_steps(world, planned: Planned, indices=None, hooks: Hooks | None = None) -> Execution:
    """Execute the plan's steps (all, or ``indices``) in ``world`` with the registered π and f_T;
    stop at the first failure."""
    from tamp.execute.policies import policy_for, termination_for

    out = Execution()
    steps = list(enumerate(zip(planned.plan.steps, planned.plan.geometry["steps"])))
    for i, (step, motion) in steps:
        if indices is not None and i not in indices:
            continue
        run = policy_for(step.skill).execute(world, step, motion, termination_for(step.skill), hooks or Hooks())
        out.runs.append(run)
        if not run.ok:
            break
    return out
