"""Lifted formulas (preconditions, goals) and effects.

Terms are plain strings: a variable starts with ``?``, anything else names an object
or constant. All names are lower case (PDDL is case-insensitive). Every node may carry
the :class:`~tamp.errors.SourcePos` it was parsed from; positions never take part in
equality.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Iterator, Union

from tamp.errors import SourcePos


def is_variable(term: str) -> bool:
    return term.startswith("?")


@dataclass(frozen=True)
class Parameter:
    """A typed variable: ``?x - block``."""

    name: str
    type: str = "object"
    pos: SourcePos | None = field(default=None, compare=False, repr=False)
    type_pos: SourcePos | None = field(default=None, compare=False, repr=False)  # of the type name

    def __str__(self) -> str:
        return f"{self.name} - {self.type}"


# -- formulas -----------------------------------------------------------------


@dataclass(frozen=True)
class Atom:
    predicate: str
    args: tuple[str, ...] = ()
    pos: SourcePos | None = field(default=None, compare=False, repr=False)
    # Of the predicate name and of each argument, so errors point at the offending token.
    name_pos: SourcePos | None = field(default=None, compare=False, repr=False)
    arg_pos: tuple[SourcePos | None, ...] = field(default=(), compare=False, repr=False)

    def __str__(self) -> str:
        return "(" + " ".join((self.predicate, *self.args)) + ")"


@dataclass(frozen=True)
class Equals:
    left: str
    right: str
    pos: SourcePos | None = field(default=None, compare=False, repr=False)
    arg_pos: tuple[SourcePos | None, ...] = field(default=(), compare=False, repr=False)  # left, right

    def __str__(self) -> str:
        return f"(= {self.left} {self.right})"


@dataclass(frozen=True)
class Not:
    arg: "Formula"
    pos: SourcePos | None = field(default=None, compare=False, repr=False)

    def __str__(self) -> str:
        return f"(not {self.arg})"


@dataclass(frozen=True)
class And:
    parts: tuple["Formula", ...] = ()
    pos: SourcePos | None = field(default=None, compare=False, repr=False)

    def __str__(self) -> str:
        return "(and" + "".join(" " + str(p) for p in self.parts) + ")"


@dataclass(frozen=True)
class Or:
    parts: tuple["Formula", ...] = ()
    pos: SourcePos | None = field(default=None, compare=False, repr=False)

    def __str__(self) -> str:
        return "(or" + "".join(" " + str(p) for p in self.parts) + ")"


@dataclass(frozen=True)
class Imply:
    antecedent: "Formula"
    consequent: "Formula"
    pos: SourcePos | None = field(default=None, compare=False, repr=False)

    def __str__(self) -> str:
        return f"(imply {self.antecedent} {self.consequent})"


@dataclass(frozen=True)
class Exists:
    variables: tuple[Parameter, ...]
    body: "Formula"
    pos: SourcePos | None = field(default=None, compare=False, repr=False)

    def __str__(self) -> str:
        return f"(exists ({_params(self.variables)}) {self.body})"


@dataclass(frozen=True)
class Forall:
    variables: tuple[Parameter, ...]
    body: "Formula"
    pos: SourcePos | None = field(default=None, compare=False, repr=False)

    def __str__(self) -> str:
        return f"(forall ({_params(self.variables)}) {self.body})"


Formula = Union[Atom, Equals, Not, And, Or, Imply, Exists, Forall]

TRUE = And(())


# -- effects ------------------------------------------------------------------


@dataclass(frozen=True)
class Literal:
    """An add (``negated=False``) or delete (``negated=True``) effect."""

    atom: Atom
    negated: bool = False
    pos: SourcePos | None = field(default=None, compare=False, repr=False)

    def __str__(self) -> str:
        return f"(not {self.atom})" if self.negated else str(self.atom)


@dataclass(frozen=True)
class AndEffect:
    parts: tuple["Effect", ...] = ()
    pos: SourcePos | None = field(default=None, compare=False, repr=False)

    def __str__(self) -> str:
        return "(and" + "".join(" " + str(p) for p in self.parts) + ")"


@dataclass(frozen=True)
class ForallEffect:
    variables: tuple[Parameter, ...]
    body: "Effect"
    pos: SourcePos | None = field(default=None, compare=False, repr=False)

    def __str__(self) -> str:
        return f"(forall ({_params(self.variables)}) {self.body})"


@dataclass(frozen=True)
class When:
    condition: Formula
    body: "Effect"
    pos: SourcePos | None = field(default=None, compare=False, repr=False)

    def __str__(self) -> str:
        return f"(when {self.condition} {self.body})"


Effect = Union[Literal, AndEffect, ForallEffect, When]


def _params(params: tuple[Parameter, ...]) -> str:
    return " ".join(str(p) for p in params)


def subformulas(formula: Formula | Effect) -> Iterator[Formula | Effect]:
    """All nodes of a formula or effect tree, depth first, the root included."""
    stack: list[Formula | Effect] = [formula]
    while stack:
        node = stack.pop()
        yield node
        if isinstance(node, (And, Or, AndEffect)):
            stack.extend(reversed(node.parts))
        elif isinstance(node, Not):
            stack.append(node.arg)
        elif isinstance(node, Imply):
            stack.extend((node.consequent, node.antecedent))
        elif isinstance(node, (Exists, Forall, ForallEffect)):
            stack.append(node.body)
        elif isinstance(node, When):
            stack.extend((node.body, node.condition))
        elif isinstance(node, Literal):
            stack.append(node.atom)
