"""Words for a domain's names: how generated instructions say objects, atoms and steps.

A domain with ``:text`` templates is said with them. Without, names are split at ``-``,
``_``, case changes (as the files spell the names: ``inTank``) and letter/digit boundaries
(``car1`` -> ``car 1``, ``at-robby`` -> ``at robby``), and a trailing letter that tells
siblings apart is split off too (``rooma``, ``roomb`` -> ``room a``, ``room b``). An atom
without a template reads as its first argument, a verb when the predicate starts with a
preposition or none is there, and the rest: ``at(ball1, rooma)`` -> ``ball 1 is at room a``, ``at-robby(roomb)`` and
``robby-at(roomb)`` -> ``robby is at room b``, ``lamp-on(lamp1)`` (type ``lamp``) -> ``lamp 1 is on``.
"""

from __future__ import annotations

import re
from collections.abc import Callable
from dataclasses import dataclass, field

from tamp.model import Problem

_BOUNDARY = re.compile(
    r"[-_\s]+|(?<=[A-Za-z])(?=[0-9])|(?<=[0-9])(?=[A-Za-z])|(?<=[a-z])(?=[A-Z])|(?<=[A-Z])(?=[A-Z][a-z])"
)
PREPOSITIONS = frozenset(
    "at in on into onto under over above below near by beside behind inside outside with without to from "
    "of off across along between".split()
)
_VERB_STARTS = frozenset("is are has have holds holding carries carrying contains containing can".split())


def split_words(name: str) -> list[str]:
    """``name`` split at separators, case changes and letter/digit boundaries, lower case."""
    return [w.lower() for w in _BOUNDARY.split(name) if w]


def sibling_splits(names, written: Callable[[str], str] = str) -> dict[str, str]:
    """Each name's words (:func:`split_words` of the name as ``written``: ``tankA`` for
    ``tanka``), with a trailing letter that tells it from a sibling split off: ``rooma``
    and ``roomb`` -> ``room a`` and ``room b``."""
    names = list(names)
    split = {n: split_words(written(n)) for n in names}
    stems: dict[str, set[str]] = {}
    for n in names:
        last = split[n][-1:] or [""]
        if len(last[0]) >= 4 and last[0].isalpha():
            stems.setdefault(last[0][:-1], set()).add(last[0][-1])
    out = {}
    for n in names:
        words = split[n]
        if words and len(words[-1]) >= 4 and len(stems.get(words[-1][:-1], ())) >= 2:
            words = [*words[:-1], words[-1][:-1], words[-1][-1]]
        out[n] = " ".join(words) or n
    return out


_AUXILIARY = re.compile(r"\b(is|are|has|have|can|was|were|does|do)\b", re.I)


def negated(text: str) -> str:
    """``text`` (an atom in words) said negated: "not" after its first auxiliary ("lamp 1 is
    not on", "the robot is not holding the knife"), else "it is not the case that ..."."""
    m = _AUXILIARY.search(text)
    if m is None:
        return "it is not the case that " + text
    return text[: m.end()] + " not" + text[m.end():]


@dataclass
class Words:
    """How one problem's objects, atoms and steps are said; ``split`` chooses split object
    names (``room b``) over the names themselves (``roomb``)."""

    problem: Problem
    split: bool = True
    names: dict[str, str] = field(init=False)

    def __post_init__(self) -> None:
        objects = self.problem.all_objects()
        self.names = sibling_splits(objects, self.problem.written) if self.split else {o: o for o in objects}

    def obj(self, name: str) -> str:
        return self.names.get(name, name)

    def type_words(self, obj: str) -> str:
        return " ".join(split_words(self.problem.written(self.problem.all_objects().get(obj, "object") or "object")))

    def atom(self, atom: tuple[str, ...], say: dict[str, str] | None = None) -> str:
        """The atom in words; ``say`` overrides how some objects are said (descriptions). A
        negative literal (:func:`tamp.llm.planners.parsing.negative`) is said negated."""
        from tamp.llm.planners.parsing import is_negative, positive

        if is_negative(atom):
            return negated(self.atom(positive(atom), say))
        pred, args = atom[0], atom[1:]
        words = [(say or {}).get(a) or self.obj(a) for a in args]
        decl = self.problem.domain.predicates.get(pred.lower())
        if decl is not None and decl.text:
            return decl.describe(tuple(words))
        return self._named(pred, args, words)

    def _named(self, pred: str, args: tuple[str, ...], words: list[str]) -> str:
        written = self.problem.written
        parts = split_words(written(pred))
        types = {t for a in args for t in split_words(written(self.problem.all_objects().get(a, "") or ""))}
        if args and len(parts) > 1:  # "lamp-on" of a lamp: the type word is the subject itself
            parts = [p for p in parts if p not in types] or parts
        phrase = " ".join(parts)
        if not args:
            return phrase
        at = next((i for i, p in enumerate(parts) if p in PREPOSITIONS), None)
        if len(args) == 1 and at is not None and len(parts) > 1 and parts[0] not in _VERB_STARTS:  # "robot-at", "at-robby": a subject and a place
            subject, relation = (parts[1:], parts[:1]) if at == 0 else (parts[:at], parts[at:])
            return f"{' '.join(subject)} is {' '.join(relation)} {words[0]}"
        # "ball 1 is at room a", "door 1 is open", "truck 1 connected to"; "ball 1 carry left"
        verb = len(args) > 1 and parts[0] not in PREPOSITIONS and not parts[0].endswith("ed")
        link = "" if verb or parts[0] in _VERB_STARTS else "is "
        return f"{words[0]} {link}{phrase}" + "".join(f" {w}" for w in words[1:])

    def step(self, skill: str, args: tuple[str, ...]) -> str:
        decl = self.problem.domain.skills.get(skill.lower())
        words = tuple(self.obj(a) for a in args)
        if decl is not None and decl.text:
            return decl.describe(words)
        return " ".join([*split_words(self.problem.written(skill.lower())), *words])


__all__ = ["PREPOSITIONS", "Words", "negated", "sibling_splits", "split_words"]
