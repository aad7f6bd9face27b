"""LLM planning against issue 8's targets: the six TableEnv tasks x seeds and the instruction suites.

Every run goes through ``tamp compare``'s runner, so a success is a plan that passed full
geometric verification and ``tamp.validate`` against the formal goal, judged by compare, not
by the planner. bfs runs in the same run as the reference. Prints, per planner (and option
normalisation when ``--normalize`` lists several): success on the tasks and on the suite
(overall and its worst family), the median run time without the model's load (the cold
load, a worker's first, reported beside it), and rejections for form (syntax, arity, unknown
names, types: structured decoding must make these 0) and for preconditions; then each
target, met or missed.

    python benchmarks/llm_planning.py                          # 6 tasks x 10 seeds + both suites x 1 seed
    python benchmarks/llm_planning.py --normalize mean,sum,pmi --seeds 3 --no-suite
    python benchmarks/llm_planning.py --quick                  # smoke: 2 tasks x 1 seed, 2 rows per suite

Writes ``results.{csv,md,png}`` into ``--out`` (tasks) and ``--out/suite`` (the suite, with
``families.csv``), and ``environment.json``: the library versions, CPU and model precision
the scores depend on (:mod:`tamp.llm.backends.platform`), also printed first. Exit 0 when every run
completed (whatever its success), 1 if one crashed.
"""

from __future__ import annotations

import argparse
import dataclasses
import json
import statistics
import sys
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

TASKS = sorted(str(p) for p in (ROOT / "domains" / "tableenv" / "problems").glob("task*.pddl"))
SUITES = [ROOT / "domains" / name / "eval" / "instructions.tsv" for name in ("tableenv", "blocks")]
LLM_PLANNERS = "saycan,text2motion,hierarchical,llmp"
# (planner, where, lowest success rate) from the issue; "suite-family" is every family of the suite
TARGETS = [("text2motion", "tasks", 0.90), ("saycan", "tasks", 0.60), ("hierarchical", "tasks", 0.60),
           ("llmp", "tasks", 0.90), ("text2motion", "suite", 0.80), ("text2motion", "suite-family", 0.60)]  # fmt: skip
MEDIAN_SECONDS = 10.0


def specs(planners: list[str], normalize: list[str]) -> list[str]:
    """Planner specs for compare's runner: each planner with each normalisation asked for."""
    out: list[str] = []
    for planner in planners:
        if planner == "bfs" or not normalize:
            out.append(planner)
        else:
            out.extend(f"{planner}:normalize={n}" for n in normalize)
    return out


def base(spec: str) -> str:
    return spec.split(":", 1)[0]


def report(task_rows: list[dict], suite_rows: list[dict], domain_of: dict[str, str] | None = None) -> list[tuple[str, bool]]:
    """The per-planner table, and (target text, met) pairs. ``domain_of``: a suite row id's
    domain, for the per-domain success line."""
    from tamp.compare.report import ALL, summarize_families

    families = summarize_families(suite_rows) if suite_rows else []
    planners = list(dict.fromkeys(r["planner"] for r in task_rows + suite_rows))
    head = f"{'planner':<28} {'tasks':>7} {'suite':>7} {'worst family':>22} {'median s':>9} {'cold load s':>12} {'form rej':>9} {'precond rej':>11}"
    print(head)
    print("-" * len(head))
    met: list[tuple[str, bool]] = []
    for planner in planners:
        mine = [r for r in task_rows if r["planner"] == planner]
        theirs = [r for r in suite_rows if r["planner"] == planner]
        rate = sum(r["success"] for r in mine) / len(mine) if mine else None
        fam = [f for f in families if f.planner == planner]
        overall = next((f.success for f in fam if f.family == ALL), None)
        worst = min((f for f in fam if f.family != ALL), key=lambda f: f.success, default=None)
        runs = mine + theirs
        median = statistics.median(r["seconds"] - r.get("llm_load_seconds", 0.0) for r in runs) if runs else 0.0
        loads = [r.get("llm_load_seconds", 0.0) for r in runs if r.get("llm_load_seconds")]
        form = sum(r.get("llm_rejected_form", 0) for r in runs)
        pre = sum(r.get("llm_rejected_precondition", 0) for r in runs)
        pct = lambda v: "-" if v is None else f"{v:.0%}"  # noqa: E731
        worst_text = "-" if worst is None else f"{worst.family} {worst.success:.0%}"
        # a worker's first run loads the model (the cold load); later runs reuse it (~0.06 s),
        # so the largest load is the cold one (a median would report the warm reuse)
        load = f"{max(loads):.2f}" if loads else "-"
        print(f"{planner:<28} {pct(rate):>7} {pct(overall):>7} {worst_text:>22} {median:>9.2f} {load:>12} {form:>9} {pre:>11}")
        name = base(planner)
        if name == "bfs":
            continue
        for target_planner, where, lowest in TARGETS:
            if target_planner != name:
                continue
            value = {"tasks": rate, "suite": overall, "suite-family": None if worst is None else worst.success}[where]
            if value is not None:
                met.append((f"{planner} {where} success {value:.0%} >= {lowest:.0%}", value >= lowest))
        met.append((f"{planner} median run {median:.2f} s <= {MEDIAN_SECONDS:g} s", median <= MEDIAN_SECONDS))
        met.append((f"{planner} form rejections {form} == 0", form == 0))
    by_domain = by_suite(suite_rows, domain_of or {})
    if len({d for _, d in by_domain}) > 1:
        print("\nsuite success by domain: " + ", ".join(f"{p} {d} {v:.0%}" for (p, d), v in by_domain.items()))
    return met


def by_suite(rows: list[dict], domain_of: dict[str, str]) -> dict[tuple[str, str], float]:
    """Success rate per (planner, domain of the suite row)."""
    groups: dict[tuple[str, str], list[bool]] = {}
    for r in rows:
        groups.setdefault((r["planner"], domain_of.get(r["problem"], "?")), []).append(bool(r["success"]))
    return {k: sum(v) / len(v) for k, v in groups.items()}


def main(argv: list[str] | None = None) -> int:
    from tamp.compare.report import write_all
    from tamp.compare.runner import jobs_for, run_all
    from tamp.compare.suite import check_suite, read_suite, suite_jobs

    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--planners", default=LLM_PLANNERS, help=f"LLM planners (default {LLM_PLANNERS}); bfs is added")
    ap.add_argument("--normalize", default="", help="comma-separated option normalisations to compare (mean,sum,pmi)")
    ap.add_argument("--seeds", type=int, default=10, help="seeds 0..N-1 per task (default 10)")
    ap.add_argument("--suite", action="append",
                    help="instruction suite TSV, repeatable (default the TableEnv and the blocks suites: issue 8's benchmark)")
    ap.add_argument("--suite-seeds", type=int, default=1, help="seeds per suite row (default 1)")
    ap.add_argument("--no-suite", action="store_true", help="the six tasks only")
    ap.add_argument("--time-limit", type=float, default=60.0, help="seconds per run (default 60)")
    ap.add_argument("--workers", type=int, default=2, help="worker processes (default 2)")
    ap.add_argument("--out", default=str(ROOT / "compare-out" / "llm_planning"), help="output folder")
    ap.add_argument("--quick", action="store_true", help="smoke run: tasks 1 and 5, one seed, two rows per suite")
    args = ap.parse_args(argv)

    planners = ["bfs", *[p.strip() for p in args.planners.split(",") if p.strip() and p.strip() != "bfs"]]
    planners = specs(planners, [n.strip() for n in args.normalize.split(",") if n.strip()])
    tasks, seeds = (TASKS[0::4], [0]) if args.quick else (TASKS, list(range(args.seeds)))
    jobs = jobs_for(tasks, planners, seeds, args.time_limit)
    n_tasks = len(jobs)
    domain_of: dict[str, str] = {}
    if not args.no_suite:
        for path in args.suite or [str(p) for p in SUITES]:
            suite = read_suite(path)
            domain_of |= {row.id: Path(path).resolve().parent.parent.name for row in suite.rows}
            check_suite(suite)
            if args.quick:
                suite = dataclasses.replace(suite, rows=suite.rows[::21][:2])
            jobs += suite_jobs(suite, planners, list(range(args.suite_seeds)), args.time_limit)
    from tamp.llm.backends import platform

    environment = platform.describe()  # the scores' last bits depend on it (tamp/llm/backends/platform.py)
    print(f"{len(jobs)} runs ({n_tasks} on the tasks), {args.workers} workers, time limit {args.time_limit:g} s", flush=True)
    print(platform.summary(environment), flush=True)
    start = time.perf_counter()
    done = [0]

    def progress(text: str) -> None:
        done[0] += 1
        print(f"  [{done[0]}/{len(jobs)}] {text} ({time.perf_counter() - start:.0f} s)", file=sys.stderr, flush=True)

    rows = run_all(jobs, args.workers, progress)
    task_rows, suite_rows = rows[:n_tasks], rows[n_tasks:]
    out = Path(args.out)
    write_all(task_rows, out)
    (out / "environment.json").write_text(json.dumps(environment, indent=2) + "\n")
    if suite_rows:
        write_all(suite_rows, out / "suite")
    print(f"\n{len(rows)} runs in {time.perf_counter() - start:.0f} s; rows in {out}/results.csv"
          + (f" and {out}/suite/" if suite_rows else "") + "\n")  # fmt: skip
    targets = report(task_rows, suite_rows, domain_of)
    print()
    return close(targets, rows)


def close(targets: list[tuple[str, bool]], rows: list[dict]) -> int:
    """Print each target, met or missed, and the first errors; the exit code (1 if a run crashed)."""
    for text, ok in targets:
        print(f"{'met   ' if ok else 'MISSED'} {text}")
    errors = [r for r in rows if r["error"]]
    for r in errors[:10]:
        print(f"error: {r['planner']} {r['problem']} seed {r['seed']}: {r['error']}")
    return 1 if errors else 0


if __name__ == "__main__":
    sys.exit(main())
