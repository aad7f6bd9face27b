"""Domains: types, predicates and skills (PDDL actions).

These are plain dataclasses: the parser builds them, and users can build them in
Python too. :func:`tamp.lang.checker.check_domain` validates either kind.
"""

from __future__ import annotations

import re
from dataclasses import dataclass, field

from tamp.errors import SourcePos
from tamp.model.formulas import TRUE, AndEffect, Effect, Formula, Parameter

SUPPORTED_REQUIREMENTS = (
    ":strips",
    ":typing",
    ":negative-preconditions",
    ":disjunctive-preconditions",
    ":equality",
    ":existential-preconditions",
    ":universal-preconditions",
    ":quantified-preconditions",
    ":conditional-effects",
    ":adl",
)


_PLACEHOLDER = re.compile(r"\{\s*(\?[^{}\s]+)\s*\}")


def render_template(text: str | None, parameters: tuple[Parameter, ...], args: tuple[str, ...], name: str) -> str:
    """Fill ``{?x}`` placeholders with arguments; without a template, ``(name arg ...)``."""
    if text is None:
        return "(" + " ".join((name, *args)) + ")"
    values = {p.name: a for p, a in zip(parameters, args)}
    return _PLACEHOLDER.sub(lambda m: values.get(m.group(1).lower(), m.group(0)), text)


class _Templated:
    """Shared by predicates and skills: arity and the natural-language rendering."""

    name: str
    parameters: tuple[Parameter, ...]
    text: str | None

    @property
    def arity(self) -> int:
        return len(self.parameters)

    def describe(self, args: tuple[str, ...]) -> str:
        """The text of a ground atom or step, e.g. ``"red is on top of blue"``; ``(name args)`` without one."""
        return render_template(self.text, self.parameters, args, self.name)


@dataclass
class Predicate(_Templated):
    """A predicate declaration, with an optional natural-language template.

    The template names parameters in braces, e.g. ``"{?a} is on {?b}"``.
    """

    name: str
    parameters: tuple[Parameter, ...] = ()
    text: str | None = None
    pos: SourcePos | None = field(default=None, compare=False, repr=False)


@dataclass
class Skill(_Templated):
    """A parameterised skill: preconditions and effects (a PDDL ``:action``).

    ``text`` is a natural-language template such as ``"pick up {?a}"`` used in LLM
    prompts. The skill's geometric implementation is bound by name (see ``skills/``).
    """

    name: str
    parameters: tuple[Parameter, ...] = ()
    precondition: Formula = TRUE
    effect: Effect = AndEffect(())
    text: str | None = None
    pos: SourcePos | None = field(default=None, compare=False, repr=False)



@dataclass
class Domain:
    """A planning domain.

    ``types`` maps every type to its parent (``object`` maps to ``None``);
    ``constants`` maps constant names to types. Names are lower case (PDDL is case
    insensitive); ``spelling`` keeps how the file wrote those it wrote otherwise
    (``incanister`` -> ``inCanister``), for the words of a name (:meth:`written`).
    """

    name: str
    requirements: tuple[str, ...] = ()
    types: dict[str, str | None] = field(default_factory=lambda: {"object": None})
    constants: dict[str, str] = field(default_factory=dict)
    predicates: dict[str, Predicate] = field(default_factory=dict)
    skills: dict[str, Skill] = field(default_factory=dict)
    file: str | None = None
    source: str | None = field(default=None, repr=False)
    positions: dict[str, SourcePos] = field(default_factory=dict, repr=False)
    spelling: dict[str, str] = field(default_factory=dict, repr=False, compare=False)

    def written(self, name: str) -> str:
        """``name`` as the domain file wrote it (``inCanister`` for ``incanister``)."""
        return self.spelling.get(name, name)

    def is_subtype(self, sub: str, sup: str) -> bool:
        """True if ``sub`` equals ``sup`` or inherits from it."""
        seen = set()
        current: str | None = sub
        while current is not None and current not in seen:
            if current == sup:
                return True
            seen.add(current)
            current = self.types.get(current)
        return False

    def skill(self, name: str) -> Skill:
        return self.skills[name.lower()]

    def to_pddl(self) -> str:
        from tamp.model.writers import WRITERS

        return WRITERS.get("domain")(self)
