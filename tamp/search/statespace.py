"""The reachable state space of a small task, for asking which fact sets can hold together.

Structured goal decoding (``tamp.llmplan.decoding``) may only propose goal sets that some
reachable state satisfies: ``on(blue, rack)`` together with ``on(blue, table)`` is well
formed but impossible. Small TAMP domains (TableEnv, the Panda towers) have a few thousand
reachable states, so they are enumerated once, vectorised like BFS; a task whose state
space exceeds ``max_states`` gets no space (``None``) and callers drop the filter.
"""

from __future__ import annotations

import numpy as np

from tamp.grounding.task import GroundTask
from tamp.search.vector import StateSet, VectorTask, _covers, pack


class StateSpace:
    """Every state reachable from the initial state, as packed uint64 rows."""

    def __init__(self, task: GroundTask, rows: np.ndarray) -> None:
        self.task = task
        self.rows = rows
        self.words = rows.shape[1]

    def __len__(self) -> int:
        return len(self.rows)

    def satisfiable(self, facts: list[int] | tuple[int, ...]) -> bool:
        """Whether some reachable state holds every fact (indices into ``task.facts``)."""
        return bool(self.count(facts))

    def count(self, facts) -> int:
        value = 0
        for f in facts:
            value |= 1 << f
        return int(_covers(self.rows, pack(value, self.words)[None, :]).sum())


def reachable_states(task: GroundTask, max_states: int = 200_000) -> StateSpace | None:
    """The reachable state space, or None when it has more than ``max_states`` states."""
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
            if total > max_states:
                return None
        frontier = np.concatenate(rows) if rows else frontier[:0]
        layers.append(frontier)
    return StateSpace(task, np.concatenate(layers))
