"""Delete-relaxation heuristics: h_max, h_add and h_FF (plus blind), by name.

All three run one generalised Dijkstra over "units" (an operator, or an operator plus
one conditional effect) with unary counters; negative preconditions are relaxed away.
The goal is a DNF: the estimate is the best over its conjunctions.
"""

from __future__ import annotations

import heapq
import math
from typing import Callable

from tamp.grounding.task import GroundTask, bits
from tamp.registry import Registry

Heuristic = Callable[[int], float]
HEURISTICS: Registry[Callable[[GroundTask], Heuristic]] = Registry("heuristic")

INF = math.inf


class _Relaxation:
    def __init__(self, task: GroundTask) -> None:
        self.task = task
        self.pre: list[tuple[int, ...]] = []
        self.add: list[tuple[int, ...]] = []
        self.op: list[int] = []
        for i, op in enumerate(task.ops):
            self._unit(op.pre.pos, op.add, i)
            for ce in op.conditional:
                self._unit(tuple(sorted(set(op.pre.pos) | set(ce.condition.pos))), ce.add, i)
        self.users: list[list[int]] = [[] for _ in range(task.num_facts)]
        for u, pre in enumerate(self.pre):
            for f in pre:
                self.users[f].append(u)
        self.free = [u for u, pre in enumerate(self.pre) if not pre]

    def _unit(self, pre: tuple[int, ...], add: tuple[int, ...], op: int) -> None:
        if add:
            self.pre.append(pre)
            self.add.append(add)
            self.op.append(op)

    def explore(self, state: int, combine: Callable, goal_facts: set[int]) -> tuple[list[float], list[int]]:
        """Costs of all facts (and each fact's best supporting unit) from ``state``."""
        n = self.task.num_facts
        cost = [INF] * n
        support = [-1] * n
        remaining = [len(p) for p in self.pre]
        acc = [0.0] * len(self.pre)
        heap: list[tuple[float, int]] = []
        for f in bits(state):
            cost[f] = 0.0
            heap.append((0.0, f))
        for u in self.free:
            self._fire(u, 1.0, cost, support, heap)
        heapq.heapify(heap)
        pending = set(goal_facts)
        while heap and pending:
            c, f = heapq.heappop(heap)
            if c > cost[f]:
                continue
            pending.discard(f)
            for u in self.users[f]:
                remaining[u] -= 1
                acc[u] = combine(acc[u], c)
                if remaining[u] == 0:
                    self._fire(u, acc[u] + 1.0, cost, support, heap)
        return cost, support

    def _fire(self, u: int, c: float, cost: list[float], support: list[int], heap: list) -> None:
        for a in self.add[u]:
            if c < cost[a]:
                cost[a] = c
                support[a] = u
                heapq.heappush(heap, (c, a))


def _goal_facts(task: GroundTask) -> set[int]:
    return {f for g in task.goals for f in g.pos}


def _cost_based(task: GroundTask, combine: Callable) -> Heuristic:
    relax, goal_facts = _Relaxation(task), _goal_facts(task)

    def h(state: int) -> float:
        cost, _ = relax.explore(state, combine, goal_facts)
        return min((_combine_all(combine, (cost[f] for f in g.pos)) for g in task.goals), default=INF)

    return h


def _combine_all(combine: Callable, values) -> float:
    out = 0.0
    for v in values:
        out = combine(out, v)
    return out


@HEURISTICS.register("hmax")
def hmax(task: GroundTask) -> Heuristic:
    """Admissible and consistent: the costliest goal fact."""
    return _cost_based(task, max)


@HEURISTICS.register("hadd")
def hadd(task: GroundTask) -> Heuristic:
    """The sum of goal-fact costs (informative, not admissible)."""
    return _cost_based(task, lambda a, b: a + b)


@HEURISTICS.register("hff")
def hff(task: GroundTask) -> Heuristic:
    """The size of a relaxed plan extracted from h_add's best supporters."""
    relax, goal_facts = _Relaxation(task), _goal_facts(task)
    add = lambda a, b: a + b  # noqa: E731

    def h(state: int) -> float:
        cost, support = relax.explore(state, add, goal_facts)
        best = min(task.goals, key=lambda g: _combine_all(add, (cost[f] for f in g.pos)), default=None)
        if best is None or any(cost[f] == INF for f in best.pos):
            return INF
        chosen: set[int] = set()
        stack = [f for f in best.pos if cost[f] > 0]
        done: set[int] = set()
        while stack:
            f = stack.pop()
            if f in done:
                continue
            done.add(f)
            u = support[f]
            if u < 0:
                continue
            chosen.add(relax.op[u])
            stack.extend(p for p in relax.pre[u] if cost[p] > 0)
        return float(len(chosen))

    return h


@HEURISTICS.register("blind")
def blind(task: GroundTask) -> Heuristic:
    """0 on goal states, 1 elsewhere."""
    return lambda state: 0.0 if task.is_goal(state) else 1.0
