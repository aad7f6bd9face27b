"""Greedy best-first search and A* over integer-bitset states."""

from __future__ import annotations

import heapq
import math

from tamp.deadline import Deadline
from tamp.grounding.task import GroundTask
from tamp.search.heuristics import HEURISTICS
from tamp.search.limits import Limits
from tamp.search.result import EXHAUSTED, UNREACHABLE, SearchResult, SearchStats


def best_first(
    task: GroundTask,
    heuristic: str = "hff",
    g_weight: float = 1.0,
    time_limit: Deadline | float | None = None,
    node_limit: int | None = None,
) -> SearchResult:
    """Best-first search on ``g_weight * g + h``: 0 gives GBFS, 1 gives A*.

    Ties go to the lower h, then to the earlier generated node, so runs are repeatable.
    A node is re-opened when a cheaper path to it is found.
    """
    limits, stats = Limits(time_limit, node_limit), SearchStats()
    if task.unreachable:
        return limits.fail(stats, UNREACHABLE, task.unreachable)
    h = HEURISTICS.get(heuristic)(task)
    start = task.init
    h0 = h(start)
    stats.evaluated = 1
    if h0 == math.inf:
        return limits.fail(stats, UNREACHABLE, "the heuristic proves the goal unreachable from the initial state")
    parent: dict[int, tuple[int, int] | None] = {start: None}
    best_g = {start: 0}
    counter = 0
    queue = [(h0, h0, counter, 0, start)]
    while queue:
        _, _, _, g, state = heapq.heappop(queue)
        if g > best_g[state]:
            continue  # a stale entry: a cheaper path was found later
        if task.is_goal(state):
            return limits.done(stats, _trace(parent, state))
        stats.expanded += 1
        if stats.expanded % 256 == 0 and (failed := limits.exceeded(stats)) is not None:
            return failed
        for op, succ in task.successors(state):
            stats.generated += 1
            g2 = g + 1
            if succ in best_g and best_g[succ] <= g2:
                continue
            value = h(succ)
            stats.evaluated += 1
            if value == math.inf:
                best_g[succ] = -1  # dead end: never expand or revisit
                continue
            best_g[succ] = g2
            parent[succ] = (state, op)
            counter += 1
            heapq.heappush(queue, (g_weight * g2 + value, value, counter, g2, succ))
        stats.peak_memory_bytes = max(stats.peak_memory_bytes, 200 * len(best_g) + 80 * len(queue))
    return limits.fail(stats, EXHAUSTED, "search space exhausted: no plan exists")


def _trace(parent: dict[int, tuple[int, int] | None], state: int) -> list[int]:
    ops = []
    while (link := parent[state]) is not None:
        state, op = link
        ops.append(op)
    ops.reverse()
    return ops


def gbfs(task: GroundTask, heuristic: str = "hff", **limits) -> SearchResult:
    return best_first(task, heuristic, 0.0, **limits)


def astar(task: GroundTask, heuristic: str = "hff", **limits) -> SearchResult:
    return best_first(task, heuristic, 1.0, **limits)
