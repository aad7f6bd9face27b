"""Closed-loop execution (Algorithm 1) in PyBullet physics against issue 9's targets.

Part 1: the six TableEnv tasks and the Panda tower tasks (the blocks problems with a
scene) x seeds, planned with bfs, no faults: success rate per task (the goal holds in the
simulated scene at the end). Part 2: the same runs with exactly one injected fault of each
kind (``KIND=1,limit=1``: the first skill the kind can act on; ``noise`` is joint tracking
noise for the whole run): the fraction of runs with the fault injected that still reached
the goal. Then the real-time factor: simulated over wall seconds (planning and motion
verification included), and over the seconds spent stepping the physics alone.

    python benchmarks/execution.py                 # every task x 10 seeds, then the faults
    python benchmarks/execution.py --seeds 3 --fault-seeds 1 --workers 2
    python benchmarks/execution.py --quick         # smoke: 2 tasks x 1 seed, each fault kind once

Targets (printed, met or missed; the exit status does not depend on them): >= 95 % success
without faults, >= 90 % recovered with one fault, >= 10x real time. Exit 1 only when a run crashed.
"""

from __future__ import annotations

import argparse
import sys
import time
import traceback
from concurrent.futures import ProcessPoolExecutor
from dataclasses import dataclass
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

TABLEENV = sorted((ROOT / "domains" / "tableenv" / "problems").glob("task*.pddl"))
TOWERS = sorted(p for p in (ROOT / "domains" / "blocks" / "problems").glob("*.pddl") if "(:scene" in p.read_text())
KINDS = ("displace", "drop", "slip", "intruder", "noise")
NOISE_STD = 0.005  # rad (the example)
TARGETS = {"success": 0.95, "recovered": 0.90, "real_time": 10.0}


@dataclass
class Run:
    task: str
    seed: int
    kind: str | None  # the fault kind, None for no faults
    success: bool = False
    status: str = ""
    reason: str = ""
    injected: int = 0
    recovered: int = 0
    skills: int = 0
    replans: int = 0
    retrials: int = 0
    sim_time: float = 0.0
    wall_time: float = 0.0
    skill_time: float = 0.0
    stepping_time: float = 0.0
    error: str = ""


def spec_of(kind: str | None) -> str | None:
    if kind is None:
        return None
    return f"noise={NOISE_STD}" if kind == "noise" else f"{kind}=1,limit=1"


def run_one(job: tuple[str, int, str | None, float]) -> Run:
    problem_path, seed, kind, time_limit = job
    import tamp

    out = Run(Path(problem_path).stem, seed, kind)
    start = time.perf_counter()
    try:
        domain = tamp.load_domain(str(Path(problem_path).parent.parent / "domain.pddl"))
        problem = tamp.load_problem(problem_path, domain, seed=seed)
        result = tamp.execute(problem, "bfs", seed=seed, faults=spec_of(kind), time_limit=time_limit)
    except Exception:  # a crash is a result of the benchmark, not the end of it
        out.error = traceback.format_exc(limit=3).strip().splitlines()[-1]
        out.wall_time = time.perf_counter() - start
        return out
    out.success, out.status, out.reason = result.success, str(result.status), result.reason
    out.injected, out.recovered = result.faults_injected, result.faults_recovered
    out.skills, out.replans, out.retrials = result.skills_executed, result.replans, result.retrials
    out.sim_time, out.wall_time = result.sim_time, result.wall_time
    out.skill_time, out.stepping_time = result.skill_time, result.stepping_time
    return out


def run_all(jobs: list, workers: int) -> list[Run]:
    if workers <= 1:
        runs = []
        for job in jobs:
            runs.append(run_one(job))
            _progress(runs[-1], len(runs), len(jobs))
        return runs
    with ProcessPoolExecutor(workers) as pool:
        runs = []
        for run in pool.map(run_one, jobs):
            runs.append(run)
            _progress(run, len(runs), len(jobs))
        return runs


def _progress(run: Run, done: int, total: int) -> None:
    what = run.kind or "no faults"
    verdict = "ok" if run.success else (run.error or f"{run.status}: {run.reason}")[:110]
    print(f"  [{done}/{total}] {run.task} seed {run.seed} ({what}): {verdict} "
          f"({run.sim_time:.1f} s sim, {run.wall_time:.1f} s wall)", file=sys.stderr, flush=True)  # fmt: skip


def pct(n: int, d: int) -> str:
    return f"{100 * n / d:5.1f} %" if d else "    -  "


def report(plain: list[Run], faulted: list[Run]) -> list[tuple[str, bool]]:
    print("\nno faults (bfs): success per task")
    print(f"{'task':28} {'runs':>5} {'success':>8} {'skills':>7} {'sim s':>7} {'wall s':>7} {'x real':>7}")
    for task in dict.fromkeys(r.task for r in plain):
        rows = [r for r in plain if r.task == task]
        sim, wall = sum(r.sim_time for r in rows), sum(r.wall_time for r in rows)
        print(f"{task:28} {len(rows):5d} {pct(sum(r.success for r in rows), len(rows)):>8} "
              f"{sum(r.skills for r in rows) / len(rows):7.1f} {sim / len(rows):7.1f} {wall / len(rows):7.1f} "
              f"{(sim / wall if wall else 0):7.1f}")  # fmt: skip
    success = sum(r.success for r in plain) / len(plain) if plain else 0.0
    print(f"{'all':28} {len(plain):5d} {pct(sum(r.success for r in plain), len(plain)):>8}")
    recovered_all = injected_all = 0
    if faulted:
        print("\none injected fault per run: recovered (goal reached after it) per kind")
        print(f"{'kind':10} {'runs':>5} {'injected':>9} {'recovered':>10} {'rate':>8} {'replans':>8} {'retrials':>9}")
        for kind in KINDS:
            rows = [r for r in faulted if r.kind == kind]
            if not rows:
                continue
            hit = [r for r in rows if r.injected]
            ok = sum(r.recovered > 0 and r.success for r in hit)
            recovered_all, injected_all = recovered_all + ok, injected_all + len(hit)
            print(f"{kind:10} {len(rows):5d} {len(hit):9d} {ok:10d} {pct(ok, len(hit)):>8} "
                  f"{sum(r.replans for r in rows) / len(rows):8.2f} "
                  f"{sum(r.retrials for r in rows) / len(rows):9.2f}")  # fmt: skip
        rate = pct(recovered_all, injected_all)
        print(f"{'all':10} {len(faulted):5d} {injected_all:9d} {recovered_all:10d} {rate:>8}")
    every = plain + faulted
    sim = sum(r.sim_time for r in every)
    wall = sum(r.wall_time for r in every)
    skills = sum(r.skill_time for r in every)
    stepping = sum(r.stepping_time for r in every)
    rtf = sim / wall if wall else 0.0
    print(f"\nsimulated {sim:.1f} s in {wall:.1f} s wall: {rtf:.1f}x real time overall (planning and motion "
          f"verification included); executing skills {sim / skills if skills else 0:.1f}x; "
          f"physics stepping alone {sim / stepping if stepping else 0:.1f}x")  # fmt: skip
    recovered = recovered_all / injected_all if injected_all else 0.0
    checks = [(f"success without faults >= {TARGETS['success']:.0%}: {success:.1%}", success >= TARGETS["success"]),
              (f"recovered with one fault >= {TARGETS['recovered']:.0%}: {recovered:.1%}",
               recovered >= TARGETS["recovered"]),
              (f"real-time factor >= {TARGETS['real_time']:g}x: {rtf:.1f}x overall", rtf >= TARGETS["real_time"]),
              (f"real-time factor >= {TARGETS['real_time']:g}x while executing skills: "
               f"{sim / skills if skills else 0:.1f}x",
               skills > 0 and sim / skills >= TARGETS["real_time"])]  # fmt: skip
    return checks


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--seeds", type=int, default=10, help="seeds 0..N-1 per task without faults (default 10)")
    ap.add_argument("--fault-seeds", type=int, help="seeds per task and fault kind (default: --seeds)")
    ap.add_argument("--workers", type=int, default=1, help="worker processes (default 1)")
    ap.add_argument("--time-limit", type=float, default=300.0, help="wall s per run (default 300)")
    ap.add_argument("--no-faults", action="store_true", help="skip part 2")
    ap.add_argument("--quick", action="store_true", help="smoke run: 2 tasks x 1 seed, each fault kind once")
    args = ap.parse_args(argv)
    tasks = [str(p) for p in TABLEENV + TOWERS]
    seeds, fault_seeds = range(args.seeds), range(args.seeds if args.fault_seeds is None else args.fault_seeds)
    fault_tasks = tasks
    if args.quick:
        tasks, seeds, fault_seeds = [str(TABLEENV[0]), str(TOWERS[0])], range(1), range(1)
        fault_tasks = [str(TOWERS[0])]
    start = time.perf_counter()
    print(f"no faults: {len(tasks)} tasks x {len(seeds)} seeds", file=sys.stderr)
    plain = run_all([(t, s, None, args.time_limit) for t in tasks for s in seeds], args.workers)
    faulted: list[Run] = []
    if not args.no_faults:
        jobs = [(t, s, k, args.time_limit) for k in KINDS for t in fault_tasks for s in fault_seeds]
        print(f"faults: {len(KINDS)} kinds x {len(fault_tasks)} tasks x {len(fault_seeds)} seeds", file=sys.stderr)
        faulted = run_all(jobs, args.workers)
    checks = report(plain, faulted)
    print(f"\ntargets ({time.perf_counter() - start:.0f} s in all):")
    for text, met in checks:
        print(f"  {'met   ' if met else 'MISSED'} {text}")
    crashed = [r for r in plain + faulted if r.error]
    for r in crashed:
        print(f"crashed: {r.task} seed {r.seed} ({r.kind or 'no faults'}): {r.error}", file=sys.stderr)
    return 1 if crashed else 0


if __name__ == "__main__":
    sys.exit(main())
