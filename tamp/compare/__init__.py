"""Compare planners on problems and seeds: ``tamp compare PROBLEM... --planners bfs,saycan --seeds 5``.

:func:`tamp.compare.runner.run_all` runs the (problem, planner, seed) jobs on a
backend (:mod:`tamp.compare.backends`: worker processes, or a Ray cluster), retrying jobs
whose worker died, streams each row into ``results.csv`` (:mod:`tamp.compare.stream`, so
``--resume`` continues a sweep) and scores each run itself (``tamp.validate`` against the formal goal, verified
geometry for scenes); :mod:`tamp.compare.report` aggregates them into a table,
``results.csv``, ``results.md`` and ``results.png``;
:mod:`tamp.compare.suite` reads instruction suites (``tamp compare --suite FILE``), whose
runs are also summarised per instruction family.
"""


from __future__ import annotations

import importlib
from typing import Any

# Loaded on first use: the ``tamp`` command imports tamp.compare.cli on every run, and the
# runner's multiprocessing imports would slow down a plain ``tamp plan``.
_LAZY = {
    "Family": "tamp.compare.suite",
    "Job": "tamp.compare.runner",
    "Verdict": "tamp.compare.runner",
    "judge": "tamp.compare.runner",
    "read_suite": "tamp.compare.suite",
    "suite_jobs": "tamp.compare.suite",
    "summarize_families": "tamp.compare.report",
    "jobs_for": "tamp.compare.runner",
    "run_all": "tamp.compare.runner",
    "run_job": "tamp.compare.runner",
    "summarize": "tamp.compare.report",
    "table": "tamp.compare.report",
    "write_all": "tamp.compare.report",
}
__all__ = sorted(_LAZY)


def __getattr__(name: str) -> Any:
    if name not in _LAZY:
        raise AttributeError(f"module 'tamp.compare' has no attribute {name!r}")
    value = getattr(importlib.import_module(_LAZY[name]), name)
    globals()[name] = value  # later look-ups skip this hook
    return value
