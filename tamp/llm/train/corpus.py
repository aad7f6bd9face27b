"""Sampled training data across several domains, and renamed copies of them: a general adapter's data.

Each folder (``domain.pddl``, ``problems/``) gives ``per_domain`` training and ``heldout``
held-out instances of :mod:`tamp.llm.train.sampled`; each of its ``renamed`` copies
(:mod:`tamp.llm.train.rename`, written to a temporary folder) as many again. Goal targets
list their atoms in ``goal_order`` with each domain's split object names as aliases.
"""

from __future__ import annotations

import sys
import tempfile
from pathlib import Path

from tamp.errors import TampError
from tamp.llm.train import data as datamod
from tamp.llm.train import sampled
from tamp.llm.train.rename import renamed_copy


def _aliases(folder: Path) -> dict[str, list[str]]:
    from tamp.lang import load_domain, load_problem

    domain = load_domain(folder / "domain.pddl")
    out: dict[str, list[str]] = {}
    for path in sorted(folder.glob("problems/*.pddl")):
        try:
            out.update(sampled.aliases(load_problem(path, domain)))
        except TampError:  # a problem sampled.generate skipped too
            continue
    return out


def generate_corpus(dirs: list[Path], per_domain: int, heldout: int, seed: int = 0, renamed: int = 0,
                    phrasings: int = 2, goals_only: bool = False, goal_order: str = "mention",
                    log=sys.stderr) -> datamod.Dataset:  # fmt: skip
    """One dataset of every folder in ``dirs`` and of ``renamed`` renamed copies of each."""
    parts = []
    with tempfile.TemporaryDirectory(prefix="tamp-renamed-") as tmp:
        for folder in dirs:
            folder = Path(folder)
            for k in range(-1, renamed):
                try:  # a copy whose renamed files do not load (a scene's colour named like an object) is skipped
                    copy = folder if k < 0 else renamed_copy(folder, Path(tmp) / f"{folder.name}-{k}", seed * 1000 + k)
                    part = sampled.generate(copy, per_domain, heldout, seed, log=log, phrasings=phrasings,
                                            goals_only=goals_only, name=copy.name)  # fmt: skip
                    part = datamod.order_goal_targets(part, goal_order, _aliases(copy))
                except TampError as err:
                    if k < 0:
                        raise
                    print(f"data: {folder.name}: renamed copy {k} skipped: {err.message}", file=log, flush=True)
                    continue
                parts.append(part)
    return datamod.merge(parts)


__all__ = ["generate_corpus"]
