"""Leakage checks: training instructions must not be (near) copies of evaluation instructions.

Protected instructions are the domain's problem files' ``:instruction`` and every
``eval/instructions.tsv`` beside it (a column named ``instruction``, else the first).
Texts are compared after normalisation (lower case, punctuation dropped, object and colour
names masked as ``X``): a pair is a near duplicate when difflib's ratio is >= 0.9 or the
token Jaccard similarity is >= 0.8.
"""

from __future__ import annotations

import csv
import difflib
import re
from dataclasses import dataclass
from pathlib import Path

RATIO = 0.9
JACCARD = 0.8
_TOKEN = re.compile(r"[a-z0-9]+")
_INSTRUCTION = re.compile(r'\(:instruction\s+"((?:[^"\\]|\\.)*)"', re.IGNORECASE)


@dataclass(frozen=True)
class Leak:
    text: str
    protected: str
    ratio: float
    jaccard: float


def normalise(text: str, names: set[str]) -> str:
    """Lower-case tokens with every name in ``names`` (and ``{role}`` placeholders) as ``X``."""
    text = re.sub(r"\{[^{}]*\}", " X ", text.lower())
    return " ".join("X" if t in names else t for t in _TOKEN.findall(text.lower()))


def protected_instructions(domain_dir: str | Path) -> list[str]:
    """The instructions of the domain's problem files and eval suites."""
    domain_dir = Path(domain_dir)
    out = []
    for path in sorted(domain_dir.glob("problems/*.pddl")):
        out += [m.group(1) for m in _INSTRUCTION.finditer(path.read_text())]
    for path in sorted(domain_dir.glob("eval/*.tsv")):
        rows = list(csv.reader(path.read_text().splitlines(), delimiter="\t"))
        rows = [r for r in rows if r and not r[0].startswith("#")]
        if not rows:
            continue
        header = [h.strip().lower() for h in rows[0]]
        column = header.index("instruction") if "instruction" in header else 0
        body = rows[1:] if "instruction" in header else rows
        out += [r[column] for r in body if len(r) > column and r[column].strip()]
    return out


def similarity(a: str, b: str, at_least: float = 0.0) -> tuple[float, float]:
    """(difflib ratio, token Jaccard) of two normalised texts. With ``at_least``, a ratio that
    difflib's upper bounds (``real_quick_ratio``, ``quick_ratio``) put below it is returned as
    that bound instead of computed: the same verdict against ``at_least``, far fewer full ratios."""
    ta, tb = set(a.split()), set(b.split())
    jaccard = len(ta & tb) / len(ta | tb) if ta | tb else 1.0
    matcher = difflib.SequenceMatcher(None, a, b, autojunk=False)
    for bound in (matcher.real_quick_ratio, matcher.quick_ratio):
        value = bound()
        if value < at_least:
            return value, jaccard
    return matcher.ratio(), jaccard


def find_leaks(texts, protected, names: set[str]) -> list[Leak]:
    """Every text that equals or nearly equals a protected instruction."""
    guarded = [(p, normalise(p, names)) for p in protected]
    leaks: list[Leak] = []
    found: dict[str, list[tuple[str, float, float]]] = {}  # normalised text -> its matches (computed once)
    for text in texts:
        norm = normalise(text, names)
        if norm not in found:
            found[norm] = []
            for original, p in guarded:
                ratio, jaccard = similarity(norm, p, at_least=RATIO)
                if ratio >= RATIO or jaccard >= JACCARD:
                    found[norm].append((original, round(ratio, 3), round(jaccard, 3)))
        # every text is reported: texts that differ only in object names leak alike
        leaks.extend(Leak(text, *match) for match in found[norm])
    return leaks


__all__ = ["JACCARD", "RATIO", "Leak", "find_leaks", "normalise", "protected_instructions", "similarity"]
