"""Breadth-first search over skills: optimal in the number of skills (the seed-001 planner).

Layer-synchronous and vectorised: each frontier layer is expanded in chunks by
:class:`~tamp.search.vector.VectorTask`, goals are tested on generation, and duplicates
are removed against every state seen so far. Plans come out of parent pointers.
"""

from __future__ import annotations

import numpy as np

from tamp.deadline import Deadline
from tamp.grounding.task import GroundTask
from tamp.search.limits import Limits
from tamp.search.result import EXHAUSTED, UNREACHABLE, SearchResult, SearchStats
from tamp.search.vector import StateSet, VectorTask


def bfs(task: GroundTask, time_limit: Deadline | float | None = None, node_limit: int | None = None) -> SearchResult:
    limits, stats = Limits(time_limit, node_limit), SearchStats()
    if task.unreachable:
        return limits.fail(stats, UNREACHABLE, task.unreachable)
    if task.is_goal(task.init):
        return limits.done(stats, [])
    vt = VectorTask(task)
    frontier = vt.init_row()
    seen = StateSet(vt.words)
    seen.insert_new(frontier)
    parents: list[np.ndarray] = []  # per layer >= 1: index of each state's parent in the layer before
    via: list[np.ndarray] = []  # per layer >= 1: the operator that generated each state
    while len(frontier):
        rows, parent, op = [], [], []
        for lo in range(0, len(frontier), vt.chunk):
            succ, p, o = vt.successors(frontier[lo : lo + vt.chunk])
            stats.expanded += min(vt.chunk, len(frontier) - lo)
            stats.generated += len(succ)
            goal = np.flatnonzero(vt.goal_mask(succ))
            if len(goal):
                first = goal[0]
                return limits.done(stats, _trace(parents, via, int(p[first]) + lo, int(o[first])))
            rows.append(succ), parent.append(p + lo), op.append(o)
            stats.peak_memory_bytes = max(stats.peak_memory_bytes, _memory(seen, parents, via, frontier, rows))
            if (failed := limits.exceeded(stats)) is not None:
                return failed
        succ, p, o = np.concatenate(rows), np.concatenate(parent), np.concatenate(op)
        new = seen.insert_new(succ)
        frontier = succ[new]
        parents.append(p[new].astype(np.int32)), via.append(o[new].astype(np.int32))
    return limits.fail(stats, EXHAUSTED, "search space exhausted: no plan exists")


def _trace(parents: list[np.ndarray], via: list[np.ndarray], index: int, last_op: int) -> list[int]:
    plan = [last_op]
    for layer in range(len(parents) - 1, -1, -1):
        plan.append(int(via[layer][index]))
        index = int(parents[layer][index])
    plan.reverse()
    return plan


def _memory(seen: StateSet, parents, via, frontier: np.ndarray, rows: list[np.ndarray]) -> int:
    return (
        seen.nbytes
        + sum(a.nbytes for a in parents)
        + sum(a.nbytes for a in via)
        + frontier.nbytes
        + 3 * sum(r.nbytes for r in rows)
    )
