"""Held-out metrics, scored the way the LLM planners score: options against each other.

- Goal-set exact match: greedy decoding over the candidate atoms, by summed token
  log-probability; a match is the decoded set equal to the gold disjunct. Every option
  carries the delimiter after its atom: ``'atom',`` (more follow) or ``'atom']]`` (the
  last), ``[`` before the first atom and a space before the others. The tokenizer writes
  ``)',`` and ``']]`` as single tokens, so an option that stops right after the closing
  quote would end in a lone ``'`` token, which training never shows there (it costs ~7 nats),
  and a bare ``]`` would split the trained ``']]`` token.
- Next-skill accuracy: the gold continuation has the highest mean log-probability among the
  applicable skills and ``'done()'``.
"""

from __future__ import annotations

import math
import time
from dataclasses import dataclass, field

from tamp.llm.backends.base import LanguageModel
from tamp.llm.train.data import Example

MAX_ATOMS = 8
METHOD = ("goal sets: greedy over atoms with their delimiter ('a', / 'a']]), summed log-probability; "
          "next skill: argmax of mean log-probability over the applicable skills and done")


@dataclass
class Metrics:
    goal_exact: float = 0.0
    goal_n: int = 0
    next_accuracy: float = 0.0
    next_n: int = 0
    by_family: dict[str, dict[str, float]] = field(default_factory=dict)
    seconds: float = 0.0


def _best(model: LanguageModel, prompt: str, options: list[str], normalize: str = "mean") -> str:
    result = model.score(prompt, options)
    best, best_value = options[0], -math.inf
    for s in result.scores:
        value = s.mean_logprob if normalize == "mean" else s.logprob
        value = value if value is not None and math.isfinite(value) else -math.inf
        if value > best_value:
            best, best_value = s.option, value
    return best


def decode_goal_set(model: LanguageModel, prompt: str, candidates: list[str]) -> list[str]:
    """Greedy decoding of one goal set after a ``goals`` prompt (which ends with ``[``)."""
    chosen: list[str] = []
    text = prompt
    while len(chosen) < MAX_ATOMS:
        rest = [a for a in candidates if a not in chosen]
        if not rest:
            break
        lead = " " if chosen else "["
        last = len(chosen) + 1 == MAX_ATOMS or len(rest) == 1
        options: dict[str, tuple[str, bool]] = {}
        for a in rest:
            options[f"{lead}{a!r}]]"] = (a, True)
            if not last:
                options[f"{lead}{a!r},"] = (a, False)
        pick = _best(model, text, list(options), normalize="sum")
        atom, closes = options[pick]
        chosen.append(atom)
        text += pick
        if closes:
            break
    return chosen


def evaluate(model: LanguageModel, examples: list[Example]) -> Metrics:
    """Goal-set exact match and next-skill accuracy of ``model`` on ``examples``."""
    started = time.perf_counter()
    metrics = Metrics()
    tallies: dict[str, list[int]] = {}  # family -> [goal hits, goals, next hits, nexts]
    goal_hits = next_hits = 0
    for e in examples:
        tally = tallies.setdefault(e.family, [0, 0, 0, 0])
        if e.kind == "goals":
            hit = sorted(decode_goal_set(model, e.prompt, e.options)) == sorted(e.gold)
            goal_hits += hit
            metrics.goal_n += 1
            tally[0] += hit
            tally[1] += 1
        elif e.kind == "next" and e.options:
            hit = _best(model, e.prompt, e.options) == e.target
            next_hits += hit
            metrics.next_n += 1
            tally[2] += hit
            tally[3] += 1
    metrics.goal_exact = round(goal_hits / metrics.goal_n, 4) if metrics.goal_n else 0.0
    metrics.next_accuracy = round(next_hits / metrics.next_n, 4) if metrics.next_n else 0.0
    metrics.by_family = {
        f: {"goal_exact": round(t[0] / t[1], 4) if t[1] else None, "goals": t[1],
            "next_accuracy": round(t[2] / t[3], 4) if t[3] else None, "nexts": t[3]}  # fmt: skip
        for f, t in sorted(tallies.items())
    }
    metrics.seconds = round(time.perf_counter() - started, 1)
    return metrics


__all__ = ["METHOD", "Metrics", "decode_goal_set", "evaluate"]
