"""Relaxed (delete-free) reachability of facts and operators from the initial state."""

from __future__ import annotations

from collections import deque
from dataclasses import dataclass

from tamp.grounding.task import GroundAtom


@dataclass(frozen=True)
class RelaxedOp:
    """What reachability needs of an operator or conditional effect: positive pre, adds."""

    pre: frozenset[GroundAtom]
    add: frozenset[GroundAtom]


def relaxed_reachable(init: set[GroundAtom], ops: list[RelaxedOp]) -> tuple[set[GroundAtom], list[bool]]:
    """Facts reachable ignoring deletes (and negative preconditions), and which ops fire.

    Unary counters: each op waits for its remaining unreached preconditions.
    """
    reached: set[GroundAtom] = set()
    waiting: dict[GroundAtom, list[int]] = {}
    remaining = [len(op.pre) for op in ops]
    fired = [False] * len(ops)
    queue: deque[GroundAtom] = deque()

    def reach(fact: GroundAtom) -> None:
        if fact not in reached:
            reached.add(fact)
            queue.append(fact)

    for i, op in enumerate(ops):
        for fact in op.pre:
            waiting.setdefault(fact, []).append(i)
    for fact in init:
        reach(fact)
    for i, op in enumerate(ops):
        if not op.pre:
            fired[i] = True
            for fact in op.add:
                reach(fact)
    while queue:
        fact = queue.popleft()
        for i in waiting.get(fact, ()):
            remaining[i] -= 1
            if remaining[i] == 0:
                fired[i] = True
                for added in ops[i].add:
                    reach(added)
    return reached, fired
