"""Ground a lifted formula under a binding and normalise it to disjunctive normal form.

A DNF is a list of ``(positive atoms, negative atoms)`` pairs of frozensets; ``[]`` is
false and ``[(∅, ∅)]`` is true. Static atoms (of predicates no skill changes) and
equalities are decided during grounding, so they never reach the search.
"""

from __future__ import annotations

from dataclasses import dataclass
from itertools import product
from typing import Callable

from tamp.errors import TampError
from tamp.grounding.task import GroundAtom
from tamp.model import And, Atom, Equals, Exists, Forall, Formula, Imply, Not, Or, Parameter

Conj = tuple[frozenset[GroundAtom], frozenset[GroundAtom]]
DNF = list[Conj]

TRUE_DNF: DNF = [(frozenset(), frozenset())]
FALSE_DNF: DNF = []

MAX_DISJUNCTS = 20_000


@dataclass
class GroundingContext:
    """What grounding needs to know: statics, and objects per type."""

    static_predicates: frozenset[str]
    static_true: frozenset[GroundAtom]
    objects_of_type: Callable[[str], list[str]]


def ground_atom(atom: Atom, binding: dict[str, str]) -> GroundAtom:
    return (atom.predicate, *(binding.get(a, a) for a in atom.args))


def _conjoin(left: DNF, right: DNF, where: str) -> DNF:
    out: dict[Conj, None] = {}
    for (p1, n1), (p2, n2) in product(left, right):
        pos, neg = p1 | p2, n1 | n2
        if pos & neg:
            continue  # contradictory disjunct
        out[(pos, neg)] = None
        if len(out) > MAX_DISJUNCTS:
            raise TampError(f"{where}: the formula has more than {MAX_DISJUNCTS} disjuncts in normal form")
    return list(out)


def _disjoin(parts: list[DNF]) -> DNF:
    out: dict[Conj, None] = {}
    for dnf in parts:
        for conj in dnf:
            if not conj[0] and not conj[1]:
                return TRUE_DNF
            out[conj] = None
    return list(out)


def _bindings(variables: tuple[Parameter, ...], ctx: GroundingContext, binding: dict[str, str]):
    domains = [ctx.objects_of_type(v.type) for v in variables]
    for values in product(*domains):
        inner = dict(binding)
        inner.update(zip((v.name for v in variables), values))
        yield inner


def to_dnf(node: Formula, binding: dict[str, str], ctx: GroundingContext, where: str, positive: bool = True) -> DNF:
    """The DNF of ``node`` (or of its negation when ``positive`` is False)."""
    if isinstance(node, Atom):
        atom = ground_atom(node, binding)
        if node.predicate in ctx.static_predicates:
            return TRUE_DNF if (atom in ctx.static_true) == positive else FALSE_DNF
        return [(frozenset([atom]), frozenset())] if positive else [(frozenset(), frozenset([atom]))]
    if isinstance(node, Equals):
        equal = binding.get(node.left, node.left) == binding.get(node.right, node.right)
        return TRUE_DNF if equal == positive else FALSE_DNF
    if isinstance(node, Not):
        return to_dnf(node.arg, binding, ctx, where, not positive)
    if isinstance(node, Imply):
        return to_dnf(Or((Not(node.antecedent), node.consequent)), binding, ctx, where, positive)
    if isinstance(node, (And, Or)):
        parts = node.parts
        conjunctive = isinstance(node, And) == positive
        return _combine([to_dnf(p, binding, ctx, where, positive) for p in parts], conjunctive, where)
    if isinstance(node, (Exists, Forall)):
        conjunctive = isinstance(node, Forall) == positive
        parts = (to_dnf(node.body, inner, ctx, where, positive) for inner in _bindings(node.variables, ctx, binding))
        return _combine(parts, conjunctive, where)
    raise TampError(f"{where}: not a formula: {node!r}")


def _combine(parts, conjunctive: bool, where: str) -> DNF:
    if not conjunctive:
        return _disjoin(list(parts))
    result = TRUE_DNF
    for part in parts:
        result = _conjoin(result, part, where)
        if not result:
            return FALSE_DNF
    return result
