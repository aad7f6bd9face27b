"""The ground task: facts indexed 0..n-1, states as integer bitsets, operators as masks."""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Iterator

GroundAtom = tuple[str, ...]  # (predicate, arg, ...)


def atom_str(atom: GroundAtom) -> str:
    return "(" + " ".join(atom) + ")"


def mask(indices: tuple[int, ...] | frozenset[int]) -> int:
    out = 0
    for i in indices:
        out |= 1 << i
    return out


def bits(value: int) -> list[int]:
    """Indices of the set bits of ``value``, ascending."""
    out = []
    while value:
        low = value & -value
        out.append(low.bit_length() - 1)
        value ^= low
    return out


@dataclass(frozen=True)
class Conjunction:
    """Positive and negative fact indices that must all hold (one disjunct of a DNF)."""

    pos: tuple[int, ...] = ()
    neg: tuple[int, ...] = ()
    pos_mask: int = field(default=0, compare=False)
    neg_mask: int = field(default=0, compare=False)

    @staticmethod
    def of(pos: tuple[int, ...], neg: tuple[int, ...]) -> "Conjunction":
        pos, neg = tuple(sorted(set(pos))), tuple(sorted(set(neg)))
        return Conjunction(pos, neg, mask(pos), mask(neg))

    def holds(self, state: int) -> bool:
        return state & self.pos_mask == self.pos_mask and not state & self.neg_mask


@dataclass(frozen=True)
class CondEffect:
    """``(when condition effect)``: fires when ``condition`` holds in the state before the skill."""

    condition: Conjunction
    add: tuple[int, ...]
    delete: tuple[int, ...]
    add_mask: int = field(default=0, compare=False)
    del_mask: int = field(default=0, compare=False)


@dataclass(frozen=True)
class GroundOp:
    """One ground skill with a conjunctive precondition (a disjunctive one is split)."""

    name: str
    args: tuple[str, ...]
    pre: Conjunction
    add: tuple[int, ...]
    delete: tuple[int, ...]
    conditional: tuple[CondEffect, ...] = ()
    add_mask: int = field(default=0, compare=False)
    del_mask: int = field(default=0, compare=False)

    def __str__(self) -> str:
        return "(" + " ".join((self.name, *self.args)) + ")"

    def applicable(self, state: int) -> bool:
        return self.pre.holds(state)

    def apply(self, state: int) -> int:
        """The successor state (PDDL semantics: deletes first, then adds; conditions read the old state)."""
        add, delete = self.add_mask, self.del_mask
        for ce in self.conditional:
            if ce.condition.holds(state):
                add |= ce.add_mask
                delete |= ce.del_mask
        return (state & ~delete) | add


@dataclass
class GroundingStats:
    facts: int = 0
    operators: int = 0
    bindings_tried: int = 0
    seconds: float = 0.0


@dataclass
class GroundTask:
    """A grounded planning task.

    ``goals`` is the goal in disjunctive normal form: any one conjunction satisfies it.
    ``unreachable`` is set (with a reason) when relaxed reachability proves the goal
    unreachable; ``goals`` is then empty.
    """

    name: str
    facts: list[GroundAtom]
    init: int
    ops: list[GroundOp]
    goals: list[Conjunction]
    stats: GroundingStats = field(default_factory=GroundingStats)
    unreachable: str | None = None

    def __post_init__(self) -> None:
        self.fact_index = {f: i for i, f in enumerate(self.facts)}

    @property
    def num_facts(self) -> int:
        return len(self.facts)

    def is_goal(self, state: int) -> bool:
        return any(g.holds(state) for g in self.goals)

    def successors(self, state: int) -> Iterator[tuple[int, int]]:
        """``(operator index, successor state)`` for every applicable operator, in order."""
        for i, op in enumerate(self.ops):
            pre = op.pre
            if state & pre.pos_mask == pre.pos_mask and not state & pre.neg_mask:
                yield i, op.apply(state)

    def state_atoms(self, state: int) -> list[str]:
        return [atom_str(self.facts[i]) for i in bits(state)]

    def fact_str(self, index: int) -> str:
        return atom_str(self.facts[index])
