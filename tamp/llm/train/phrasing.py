"""Generic instructions for a goal, in SayCan's seven families, with no domain's templates.

Every family renders a goal (a few ground atoms, or one atom with an existential object)
through :class:`tamp.llm.planners.verbalise.Words`, so the same frames serve any domain. Each
family has training frames and held-out frames (``HELDOUT``): held-out instances are said
only with frames training never used.
"""

from __future__ import annotations

import random
from dataclasses import dataclass

from tamp.llm.planners.verbalise import Words

# family -> (SayCan family, training frames, held-out frames); {A}: the atoms in words, {S}: a step
FRAMES: dict[str, tuple[str, list[str], list[str]]] = {
    "imperative": ("primitive", ["Make it so that {A}.", "Get it done: {A}.", "Arrange that {A}.", "{A}, please.",
                                 "Change things so that {A}."],
                   ["Bring it about that {A}.", "Your job: {A}."]),
    "step": ("verbs", ["{S}.", "Please {S}.", "{S} now.", "Go and {S}."], ["Now {S}.", "Could you {S}?"]),
    "polite": ("paraphrase", ["Could you please make sure that {A}?", "I would like {A}.", "Please see to it that {A}.",
                              "Would you kindly arrange that {A}?", "It would be great if {A}."],
               ["Can you help me so that {A}?", "I'd appreciate it if {A}."]),
    "make-sure": ("paraphrase", ["Make sure that {A}.", "Ensure that {A}.", "Make sure {A}.", "See that {A}."],
                  ["Be sure that {A}.", "Check that in the end {A}."]),
    "list": ("long-horizon", ["I need the following: {L}.", "Goals: {L}.", "Do all of this: {L}.", "{L}."],
             ["Here is what I want: {L}.", "The tasks are: {L}."]),
    "ordering": ("long-horizon", ["First make sure {A1}, then {R}.", "Start so that {A1}; after that {R}.",
                                  "{A1} first, and then {R}."],
                 ["To begin, {A1}; next, {R}."]),
    "count": ("nouns", ["Make sure {C}.", "I want it so that {C}.", "{C}, please."], ["Arrange that {C}."]),
    "described": ("state", ["Make sure that {A}.", "Make it so that {A}.", "Please arrange that {A}."],
                  ["See to it that {A}."]),
    "exists": ("nouns", ["Make sure that {A}.", "Make it so that {A}.", "I just need {A}."], ["All I want is that {A}."]),
    "structured": ("structured", ["{F}", "Goal: {F}.", "goal: {F}"], ["Target state: {F}."]),
}
FAMILIES = tuple(FRAMES)
ANY_WORDS = ("a", "any", "some", "one")


def join(items: list[str]) -> str:
    """``a``, ``a and b``, ``a, b and c``."""
    if len(items) < 2:
        return "".join(items)
    return ", ".join(items[:-1]) + " and " + items[-1]


@dataclass(frozen=True)
class Said:
    family: str
    saycan: str
    instruction: str


def frame(family: str, rng: random.Random, heldout: bool) -> str:
    saycan, train, held = FRAMES[family]
    return rng.choice(held if heldout else train)


def structured(atoms: list[tuple[str, ...]], rng: random.Random) -> str:
    """``atoms`` written in a domain's syntax, functional or PDDL; negative literals as
    ``not p(a)`` or ``(not (p a))``."""
    from tamp.llm.planners.parsing import is_negative, pddl_literal, positive

    functional = rng.random() < 0.5
    texts = []
    for literal in atoms:
        a = positive(literal)
        functional_text = ("not " if is_negative(literal) else "") + f"{a[0]}({', '.join(a[1:])})"
        texts.append(functional_text if functional else pddl_literal(literal))
    return rng.choice([" and ", ", ", "; ", " "] if not functional else [" and ", ", ", "; "]).join(texts)


def say(family: str, atoms: list[tuple[str, ...]], words: Words, rng: random.Random, heldout: bool,
        step: str = "", say_as: dict[str, str] | None = None, count: str = "") -> str:  # fmt: skip
    """The instruction of ``family`` for ``atoms``; ``step``: the achieving skill in words
    (family ``step``); ``say_as``: object descriptions; ``count``: the counted phrase."""
    text = frame(family, rng, heldout)
    phrases = [words.atom(a, say_as) for a in atoms]
    fields = {"A": join(phrases), "S": step, "C": count, "F": structured(atoms, rng),
              "L": rng.choice(["; ", ", "]).join(phrases), "A1": "".join(phrases[:1]), "R": join(phrases[1:] or phrases)}  # fmt: skip
    for key in sorted(fields, key=len, reverse=True):
        text = text.replace("{" + key + "}", fields[key])
    return text[0].upper() + text[1:]


__all__ = ["ANY_WORDS", "FAMILIES", "FRAMES", "Said", "join", "say", "structured"]
