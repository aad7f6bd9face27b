"""Search results as skill steps: operator indices to :class:`~tamp.plan.Step` lists, and plan
enumeration over a problem (grounded here), for the planners and geometric verification."""

from __future__ import annotations

from typing import Iterator

from tamp.deadline import Deadline
from tamp.grounding import GroundTask, ground
from tamp.model import Problem
from tamp.plan import Step
from tamp.search.enumerate import enumerate_plans as _enumerate


def steps_of(task: GroundTask, ops: list[int]) -> list[Step]:
    return [Step(task.ops[i].name, task.ops[i].args) for i in ops]


def enumerate_plans(
    problem: Problem,
    max_length: int | None = None,
    allow_loops: bool = False,
    time_limit: Deadline | float | None = None,
    node_limit: int | None = None,
) -> Iterator[list[Step]]:
    """Distinct plans (step lists) in nondecreasing length; see :mod:`tamp.search.enumerate`."""
    task = ground(problem)
    seen: set[tuple[Step, ...]] = set()
    for ops in _enumerate(task, max_length, allow_loops, time_limit, node_limit):
        steps = steps_of(task, ops)
        key = tuple(steps)
        if key not in seen:  # split disjunctive preconditions give the same steps twice
            seen.add(key)
            yield steps
