"""Abbreviated names, as IPC-style domains write them: ``prtd`` (printed), ``rm-a`` (room A),
``gls`` (glossy), ``rpt1`` (report 1).

A name part *abbreviates* an English word when it has at least two letters and no vowel
(``a e i o u y``) after its first, starts with the word's first letter and goes on with its
next consonant, and its letters appear in the word in order, the word at most four times as
long ("rpt" in "report", "dsk" in "desk", "bk" in "booklet"; "crd" is card, not cleared); a final ``d`` may stand for a past tense the word does not
have ("prtd" for "print", not "printer"). Parts with vowels are words already and are compared as words.

The lexical grounding (:mod:`tamp.llm.planners.grounding`) reads an instruction's words through
this: "room A" names ``rm-a`` (:func:`spelled_out`), "the booklet" names ``bk1`` when it
alone has that part, "both reports" means ``rpt1`` and ``rpt2``, and "printed" says the
predicate ``prtd``. Nothing here names a domain.
"""

from __future__ import annotations

import re

from tamp.llm.planners.verbalise import split_words

VOWELS = frozenset("aeiouy")
MAX_STRETCH = 4  # a word at most this many times as long as the part it is abbreviated by
_TOKEN = re.compile(r"[A-Za-z0-9]+")


def abbreviated(part: str) -> bool:
    """Whether a name part reads as an abbreviation: two or more letters, no vowel after the first."""
    return len(part) >= 2 and part.isalpha() and not (set(part[1:].lower()) & VOWELS)


def abbreviates(part: str, word: str) -> bool:
    """Whether the name part ``part`` abbreviates the English ``word`` (see the module doc)."""
    part, word = part.lower(), word.lower()
    if not abbreviated(part) or not word.isalpha() or word == part or word[0] != part[0]:
        return False
    if not len(part) < len(word) <= MAX_STRETCH * len(part):
        return False
    if part[1] != next((ch for ch in word[1:] if ch not in VOWELS), ""):
        return False  # the part's second letter is the word's second consonant: "crd" is card, not cleared
    if _in_order(part, word):
        return True
    # "prtd" for "print" (the word ends where the part's stem does), not for "printer"
    return len(part) >= 3 and part.endswith("d") and word.endswith(part[-2]) and _in_order(part[:-1], word)


def _in_order(letters: str, word: str) -> bool:
    it = iter(word)
    return all(ch in it for ch in letters)


def spelled_out(instruction: str, objects, written=str) -> str:
    """``instruction`` with every object said by the words its abbreviated name stands for
    written as that name: "room A" -> ``rm-a``, "report 2" -> ``rpt2``. Each token matches a
    name part as itself or a word the part abbreviates, at least one by abbreviation; a part
    of one letter must be said as a capital ("room A", not "room a": "a" is a word). Names
    are split as ``written`` spells them."""
    spoken = {}
    for name in objects:
        parts = split_words(written(name))
        if any(abbreviated(p) for p in parts):
            spoken[name] = parts
    if not spoken:
        return instruction
    tokens = list(_TOKEN.finditer(instruction))
    out, at, i = [], 0, 0
    while i < len(tokens):
        match = _longest(tokens, i, spoken, instruction)
        if match is None:
            i += 1
            continue
        name, k = match
        out += [instruction[at : tokens[i].start()], name]
        at, i = tokens[i + k - 1].end(), i + k
    return "".join(out) + instruction[at:]


def _longest(tokens, i: int, spoken: dict[str, list[str]], text: str) -> tuple[str, int] | None:
    """The object name of the most parts said from token ``i`` on, with its token count."""
    best = None
    for name, parts in spoken.items():
        k = len(parts)
        if i + k > len(tokens) or (best is not None and k <= best[1]):
            continue
        run = tokens[i : i + k]
        if any(text[a.end() : b.start()].strip(" -") for a, b in zip(run, run[1:])):
            continue  # the words of one name stand together
        said = [_said_as(p, t.group()) for p, t in zip(parts, run)]
        if all(said) and "short" in said:
            best = (name, k)
    return best


def _said_as(part: str, token: str) -> str | None:
    """``"same"`` when ``token`` is ``part``, ``"short"`` when ``part`` abbreviates it, else None."""
    if len(part) == 1 and part.isalpha():
        return "same" if token == part.upper() else None
    if token.lower() == part:
        return "same"
    return "short" if abbreviates(part, token) else None


__all__ = ["abbreviated", "abbreviates", "spelled_out"]
