"""Text2Motion's TableEnv: search against LLM planning on the six tasks, every plan verified geometrically.

Run from the repository root:  python examples/tableenv.py [--seed N] [--workers W] [--out DIR] [--render DIR]

Each task is planned by bfs (breadth-first search over the skills, the optimal plan), llmp
(the language model reads the goal from the instruction, search plans to it) and
text2motion (the language model proposes each step, geometry checks it). One table
(success, plan length, time, LLM calls) is printed, and results.csv, results.md and the
chart results.png go into --out. The hook tasks show the point of verification: the direct
plan (pick the box) fails geometrically, and the planners find the plan with the hook.
Exit 0 when every run completed (a plan that fails is a result), 1 when one crashed.
"""

from __future__ import annotations

import argparse
import sys
import time
from pathlib import Path

import tamp

TABLEENV = Path(__file__).resolve().parents[1] / "domains" / "tableenv"
PLANNERS = ("bfs", "llmp", "text2motion")


def compare(paths: list[Path], seed: int, workers: int, out: Path) -> list[dict]:
    """Every task with every planner of :data:`PLANNERS` (``tamp compare``'s runner); the summary."""
    from tamp.compare.report import table, write_all
    from tamp.compare.runner import jobs_for, run_all
    from tamp.progress import numbered_lines

    # 120 s, the planners' default: a worker's first LLM run also loads the model, which on a fresh
    # install (cold caches, both workers at once) took 60 s in CI
    jobs = jobs_for([str(p) for p in paths], list(PLANNERS), [seed], time_limit=120)
    rows = run_all(jobs, workers=workers, progress=numbered_lines(len(jobs)))
    summary, written = write_all(rows, out)
    print(table(summary))
    print(f"wrote {written['csv']}, {written['md']}, {written['png']}")
    return summary


def render_bfs(paths: list[Path], seed: int, folder: Path) -> None:
    """One PNG of key frames per task, of bfs's verified plan."""
    from tamp.sim.render import render

    domain = tamp.load_domain(TABLEENV / "domain.pddl")
    folder.mkdir(parents=True, exist_ok=True)
    for path in paths:
        problem = tamp.load_problem(path, domain, seed=seed)
        plan = tamp.plan(problem, "bfs", seed=seed, time_limit=30)
        if plan.solved:
            print(f"rendered {render(problem.initial_scene, plan.geometry, folder / f'{problem.name}.png')}")


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--seed", type=int, default=0, help="scene and planner seed (default 0)")
    parser.add_argument("--workers", type=int, default=2, help="worker processes (default 2)")
    parser.add_argument("--out", type=Path, default=Path("compare-out") / "tableenv", help="results folder")
    parser.add_argument("--render", type=Path, metavar="DIR", help="also write one PNG of key frames per task (bfs)")
    args = parser.parse_args()
    start = time.perf_counter()
    paths = sorted((TABLEENV / "problems").glob("*.pddl"))
    summary = compare(paths, args.seed, max(1, args.workers), args.out)
    if args.render:
        render_bfs(paths, args.seed, args.render)
    solved = {p: sum(s["success"] == 1.0 for s in summary if s["planner"] == p) for p in PLANNERS}
    print(f"== solved per planner: {', '.join(f'{p} {n}/{len(paths)}' for p, n in solved.items())}"
          f" in {time.perf_counter() - start:.1f} s (seed {args.seed})")
    return 1 if any(s["errors"] for s in summary) else 0  # as tamp compare: a failed plan is a result, a crash is not


if __name__ == "__main__":
    sys.exit(main())
