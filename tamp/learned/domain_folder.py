"""The domain folder a learned component trains on: ``domain.pddl`` and the scene problems
under ``problems/`` (``tamp train-feasibility``, ``train-predicates``, ``train-skills``)."""

from __future__ import annotations

from pathlib import Path

from tamp.errors import TampError


def domain_problems(domain_dir: str | Path):
    """(domain, [(path, problem file has a scene)]) of a domain folder (``domain.pddl``, ``problems/``)."""
    import tamp

    root = Path(domain_dir)
    domain_file = root / "domain.pddl"
    if not domain_file.is_file():
        raise TampError(f"{root}: no domain.pddl in this folder")
    domain = tamp.load_domain(str(domain_file))
    problems = []
    for path in sorted((root / "problems").glob("*.pddl")):
        problem = tamp.load_problem(str(path), domain, seed=0)
        if problem.scene is not None:
            problems.append(path)
    if not problems:
        raise TampError(f"{root}: no problem with a scene in {root / 'problems'}")
    return domain, problems
