"""The reachable state space of a small task, for asking which fact sets can hold together.

Structured goal decoding (``tamp.llm.planners.decoding``) may only propose goal sets that some
reachable state satisfies: ``on(blue, rack)`` together with ``on(blue, table)`` is well
formed but impossible. Small TAMP domains (TableEnv, the Panda towers) have a few thousand
reachable states, so they are enumerated once, vectorised like BFS; a task whose state
space exceeds ``max_states`` (or takes longer than its deadline) gets no space (``None``)
and callers drop the filter.
"""

from __future__ import annotations

import numpy as np

from tamp.grounding.task import GroundTask
from tamp.search.vector import StateSet, VectorTask, covers, disjoint, pack, row_hash


class StateSpace:
    """Every state reachable from the initial state, as packed uint64 rows."""

    def __init__(self, task: GroundTask, rows: np.ndarray, vector: VectorTask | None = None) -> None:
        self.task = task
        self.rows = rows
        self.words = rows.shape[1]
        self._vector = vector
        self._order: np.ndarray | None = None  # row indices sorted by hash (for find)
        self._hashes: np.ndarray | None = None
        self._edges: tuple[np.ndarray, np.ndarray] | None = None

    def __len__(self) -> int:
        return len(self.rows)

    def satisfiable(self, facts: list[int] | tuple[int, ...]) -> bool:
        """Whether some reachable state holds every fact (indices into ``task.facts``)."""
        return bool(self.count(facts))

    def count(self, facts) -> int:
        return int(self.holding(facts).sum())

    def holding(self, facts, avoid=()) -> np.ndarray:
        """Per state, whether it holds every fact and none of ``avoid`` (indices into ``task.facts``)."""
        out = covers(self.rows, pack(sum(1 << f for f in set(facts)), self.words)[None, :])
        if avoid:
            out &= disjoint(self.rows, pack(sum(1 << f for f in set(avoid)), self.words)[None, :])
        return out

    def open_facts(self, facts, avoid=()) -> tuple[int, int]:
        """Over the states that hold every fact and none of ``avoid``: (the facts some of them
        hold, the facts some of them lack), as ground-task bitsets. A set of literals can take
        one more, ``f`` or ``not f``, exactly when its bit is in the first or the second: one
        pass over the states instead of one per literal."""
        rows = self.rows[self.holding(facts, avoid)]
        if not len(rows):
            return 0, 0
        some = np.bitwise_or.reduce(rows, axis=0)
        every = np.bitwise_and.reduce(rows, axis=0)
        full = (1 << self.task.num_facts) - 1
        return _value(some), full & ~_value(every)

    def find_rows(self, rows: np.ndarray) -> np.ndarray:
        """Each row's index in the space, -1 for a row that is not in it."""
        if self._order is None:
            h = row_hash(self.rows)
            self._order = np.argsort(h, kind="stable")
            self._hashes = h[self._order]
        h = row_hash(rows)
        at = np.minimum(np.searchsorted(self._hashes, h), len(self._hashes) - 1)
        out = np.full(len(rows), -1, dtype=np.intp)
        # equal hashes are adjacent: scan them (one for one-word states, where the hash is the row)
        for shift in range(len(self._hashes)):
            idx = at + shift
            live = (out < 0) & (idx < len(self._hashes))
            live[live] &= self._hashes[idx[live]] == h[live]
            if not live.any():
                break
            cand = self._order[idx[live]]
            same = (self.rows[cand] == rows[live]).all(axis=1)
            out[np.flatnonzero(live)[same]] = cand[same]
        return out

    def find(self, value: int) -> int:
        """The index of the state ``value`` (a ground-task bitset), -1 when it is not reachable."""
        return int(self.find_rows(pack(value, self.words)[None, :])[0])

    def edges(self) -> tuple[np.ndarray, np.ndarray]:
        """Every transition as (parent index, child index) arrays, computed once."""
        if self._edges is None:
            vt = self._vector or VectorTask(self.task)
            parents, children = [], []
            for lo in range(0, len(self.rows), vt.chunk):
                succ, parent, _ = vt.successors(self.rows[lo : lo + vt.chunk])
                parents.append(parent + lo)
                children.append(self.find_rows(succ))
            self._edges = (np.concatenate(parents), np.concatenate(children))
        return self._edges

    def distances(self, facts, avoid=()) -> np.ndarray:
        """Per state, the fewest steps to a state that holds every fact and none of ``avoid``
        (indices into ``task.facts``); -1 where no such state is reachable (breadth-first,
        backwards)."""
        dist = np.full(len(self.rows), -1, dtype=np.int64)
        frontier = self.holding(facts, avoid)
        dist[frontier] = 0
        parent, child = self.edges()
        depth = 0
        while frontier.any():
            depth += 1
            reached = parent[frontier[child]]
            reached = reached[dist[reached] < 0]
            frontier = np.zeros(len(self.rows), dtype=bool)
            frontier[reached] = True
            dist[reached] = depth
        return dist


MAX_STATES = 2_000_000  # ~0.3 KB each with the edges: a few hundred MB at most


def reachable_states(task: GroundTask, max_states: int = MAX_STATES, deadline=None) -> StateSpace | None:
    """The reachable state space, or None when it has more than ``max_states`` states or
    ``deadline`` (a :class:`~tamp.deadline.Deadline`) passes before it is enumerated."""
    vt = VectorTask(task)
    frontier = vt.init_row()
    seen = StateSet(vt.words)
    seen.insert_new(frontier)
    layers = [frontier]
    total = 1
    while len(frontier):
        rows = []
        for lo in range(0, len(frontier), vt.chunk):
            succ, _, _ = vt.successors(frontier[lo : lo + vt.chunk])
            rows.append(succ[seen.insert_new(succ)])
            total += len(rows[-1])
            if total > max_states or (deadline is not None and deadline.expired()):
                return None
        frontier = np.concatenate(rows) if rows else frontier[:0]
        layers.append(frontier)
    return StateSpace(task, np.concatenate(layers), vt)


def _value(words: np.ndarray) -> int:
    """A packed row as the ground-task bitset it packs."""
    return sum(int(w) << (64 * k) for k, w in enumerate(words))
