"""Task and motion planning on every TableEnv and blocks task: verified plans over seeds.

For each task and seed, the scene is sampled with that seed (a different geometric
instance) and ``tamp.plan(problem, "bfs", seed=seed)`` must return a plan that passed
geometric verification within the time limit, on one core. Prints per task: success
rate, median and maximum time, median plan length and candidates verified; then the
worst task x seed, and the TableEnv targets: median per task <= 1 s, no task x seed over
10 s.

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
TARGET_MEDIAN_S = 1.0  # per TableEnv task
TARGET_WORST_S = 10.0  # any TableEnv task x seed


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
    times, cpu, lengths, candidates, solved = [], [], [], [], 0
    failures = []
    for seed in range(seeds):
        problem = tamp.load_problem(path, domain, seed=seed)
        start, cpu_start = time.perf_counter(), time.process_time()
        plan = tamp.plan(problem, "bfs", seed=seed, time_limit=time_limit)
        seconds = time.perf_counter() - start
        times.append(seconds)
        cpu.append(time.process_time() - cpu_start)  # what a busy machine's wall time hides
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
        "worst_seed": times.index(max(times)),
        "median_cpu_s": statistics.median(cpu),
        "max_cpu_s": max(cpu),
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
    print(f"{'task':34s} {'success':>8s} {'median s':>9s} {'max s':>7s} {'cpu median/max s':>17s} {'length':>7s} {'candidates':>10s}")
    for r in rows:
        length = "-" if r["length"] is None else f"{r['length']:g}"
        cpu = f"{r['median_cpu_s']:.2f}/{r['max_cpu_s']:.2f}"
        print(
            f"{r['task']:34s} {r['solved']:>4d}/{r['seeds']:<3d} {r['median_s']:9.2f} {r['max_s']:7.2f} {cpu:>17s}"
            f" {length:>7s} {r['candidates']:>10g}"
        )
        for failure in r["failures"]:
            print(f"    {failure}")
    ok = all(r["solved"] == r["seeds"] for r in rows)
    print(f"\nevery task verified on {args.seeds}/{args.seeds} seeds within {args.time_limit:g} s: {'YES' if ok else 'NO'}")
    worst = max(rows, key=lambda r: r["max_s"], default=None)
    if worst is not None:
        print(f"worst task x seed: {worst['task']} seed {worst['worst_seed']}, {worst['max_s']:.2f} s")
    table = [r for r in rows if r["task"].startswith("tableenv/")]
    if table:
        slowest = max(table, key=lambda r: r["median_s"])
        worst_t = max(table, key=lambda r: r["max_s"])
        for label, value, target in (
            (f"TableEnv median per task (slowest: {slowest['task']})", slowest["median_s"], TARGET_MEDIAN_S),
            (f"TableEnv worst task x seed ({worst_t['task']} seed {worst_t['worst_seed']})", worst_t["max_s"], TARGET_WORST_S),
        ):
            print(f"target {label} <= {target:g} s: {'met' if value <= target else 'MISSED'} ({value:.2f} s)")
    return 0


if __name__ == "__main__":
    sys.exit(main())
