"""Compare planners on problems and seeds: ``tamp compare PROBLEM... --planners bfs,saycan --seeds 5``.

:func:`tamp.compare.runner.run_all` runs the (problem, planner, seed) jobs in worker
processes and scores each run from the plan's final scene; :mod:`tamp.compare.report`
aggregates them into a table, ``results.csv``, ``results.md`` and ``results.png``.
"""

from tamp.compare.report import summarize, table, write_all
from tamp.compare.runner import Job, jobs_for, run_all, run_job

__all__ = ["Job", "jobs_for", "run_all", "run_job", "summarize", "table", "write_all"]
