"""Enumerate distinct plans in nondecreasing length.

Best-first search over *paths* (not states) ordered by ``g + h_max``: h_max is
consistent, so every goal path of length L is popped before any path whose estimate
exceeds L. A path ends at its first goal state, so no plan extends a shorter one.
The geometric planner backtracks over this stream; the hierarchical LLM planner ranks it.
"""

from __future__ import annotations

import heapq
import math
from typing import Iterator

from tamp.deadline import Deadline
from tamp.grounding.task import GroundTask
from tamp.search.heuristics import hmax


def enumerate_plans(
    task: GroundTask,
    max_length: int | None = None,
    allow_loops: bool = False,
    time_limit: Deadline | float | None = None,
    node_limit: int | None = None,
) -> Iterator[list[int]]:
    """Yield operator-index sequences, each a plan, shortest first; ties in a fixed order.

    ``allow_loops=False`` skips paths that revisit a state (their loop-free shortcut is
    enumerated already). Stops when the space, ``max_length`` or a limit runs out.
    """
    if task.unreachable:
        return
    h = hmax(task)
    cache: dict[int, float] = {}

    def estimate(state: int) -> float:
        if state not in cache:
            cache[state] = h(state)
        return cache[state]

    deadline = Deadline.of(time_limit)
    # A node is (state, op, parent node); paths share prefixes.
    root = (task.init, -1, None)
    counter = 0
    queue = [(estimate(task.init), 0, counter, root)]
    expanded = 0
    while queue:
        f, neg_g, _, node = heapq.heappop(queue)
        state, g = node[0], -neg_g
        if max_length is not None and f > max_length:
            return
        if task.is_goal(state):
            yield _ops(node)
            continue
        expanded += 1
        if node_limit is not None and expanded > node_limit:
            return
        if expanded % 128 == 0 and deadline.expired():
            return
        on_path = None if allow_loops else _states(node)
        for op, succ in task.successors(state):
            if on_path is not None and succ in on_path:
                continue
            value = estimate(succ)
            if value == math.inf:
                continue
            counter += 1
            # Deeper paths first among equal f: they reach plans sooner.
            heapq.heappush(queue, (g + 1 + value, -(g + 1), counter, (succ, op, node)))


def _ops(node) -> list[int]:
    out = []
    while node[2] is not None:
        out.append(node[1])
        node = node[2]
    out.reverse()
    return out


def _states(node) -> set[int]:
    out = set()
    while node is not None:
        out.add(node[0])
        node = node[2]
    return out
