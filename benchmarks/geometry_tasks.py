"""Task and motion planning on every TableEnv and blocks task: verified plans over seeds.

For each task and seed, the scene is sampled with that seed (a different geometric
instance) and ``tamp.plan(problem, "bfs", seed=seed)`` must return a plan that passed
geometric verification within the time limit, on one core. Prints per task: success
rate, median and maximum time, median plan length and candidates verified.

    python benchmarks/geometry_tasks.py                 # 10 seeds, 30 s each
    python benchmarks/geometry_tasks.py --seeds 3 --tasks 'tableenv/task4*'
"""

from __future__ import annotations

import argparse
import fnmatch
import os
import statistics
import sys
import time
from pathlib import Path

os.environ.setdefault("OMP_NUM_THREADS", "1")  # one core, as the targets are stated

import tamp  # noqa: E402

ROOT = Path(__file__).resolve().parents[1]
FAMILIES = ("tableenv", "blocks")


def tasks(patterns: list[str]) -> list[Path]:
    found = []
    for family in FAMILIES:
        for path in sorted((ROOT / "domains" / family / "problems").glob("*.pddl")):
            label = f"{family}/{path.stem}"
            text = path.read_text()
            if "(:scene" in text and any(fnmatch.fnmatch(label, p) for p in patterns):
                found.append(path)
    return found


def run(path: Path, seeds: int, time_limit: float) -> dict:
    domain = tamp.load_domain(path.parents[1] / "domain.pddl")
    times, lengths, candidates, solved = [], [], [], 0
    failures = []
    for seed in range(seeds):
        problem = tamp.load_problem(path, domain, seed=seed)
        start = time.perf_counter()
        plan = tamp.plan(problem, "bfs", seed=seed, time_limit=time_limit)
        seconds = time.perf_counter() - start
        times.append(seconds)
        candidates.append(plan.stats.get("geometry", {}).get("candidates_verified", 0))
        if plan.solved and seconds <= time_limit:
            solved += 1
            lengths.append(len(plan))
        else:
            failures.append(f"seed {seed}: {plan.reason}")
    return {
        "task": f"{path.parents[1].name}/{path.stem}",
        "solved": solved,
        "seeds": seeds,
        "median_s": statistics.median(times),
        "max_s": max(times),
        "length": statistics.median(lengths) if lengths else None,
        "candidates": statistics.median(candidates),
        "failures": failures,
    }


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--seeds", type=int, default=10)
    parser.add_argument("--time-limit", type=float, default=30.0)
    parser.add_argument("--tasks", nargs="+", default=["*"], metavar="PATTERN", help="e.g. 'tableenv/task4*'")
    args = parser.parse_args(argv)
    rows = [run(path, args.seeds, args.time_limit) for path in tasks(args.tasks)]
    print(f"{'task':34s} {'success':>8s} {'median s':>9s} {'max s':>7s} {'length':>7s} {'candidates':>10s}")
    for r in rows:
        length = "-" if r["length"] is None else f"{r['length']:g}"
        print(f"{r['task']:34s} {r['solved']:>4d}/{r['seeds']:<3d} {r['median_s']:9.2f} {r['max_s']:7.2f} {length:>7s} {r['candidates']:>10g}")
        for failure in r["failures"]:
            print(f"    {failure}")
    ok = all(r["solved"] == r["seeds"] for r in rows)
    print(f"\nevery task verified on {args.seeds}/{args.seeds} seeds within {args.time_limit:g} s: {'YES' if ok else 'NO'}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
