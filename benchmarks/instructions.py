"""Check that every instruction of the suites is achievable: plan each goal with bfs.

For each row of ``domains/*/eval/instructions.tsv`` (or the files given), the problem is the
scene template (sampled with each seed) with the row's instruction and goal; the plan of
``tamp.plan(problem, "bfs", seed=0)`` is judged as ``tamp compare`` judges a run
(:func:`tamp.compare.runner.judge`: ``tamp.validate`` against the formal goal, verified
geometry for scenes). A row also fails when its goal already holds in the initial state.
Prints one line per row and seed, then the count per family; exit 1 when any row fails.

    python benchmarks/instructions.py                       # both suites, seed 0 (a few minutes)
    python benchmarks/instructions.py --seeds 3 --only te-l5,bl-l3
"""

from __future__ import annotations

import argparse
import sys
import time
from dataclasses import dataclass
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

import tamp  # noqa: E402
from tamp.compare.runner import Verdict, goal_scores, judge  # noqa: E402
from tamp.compare.suite import Family, check_row, load_templates, read_suite  # noqa: E402

SUITES = sorted(ROOT.glob("domains/*/eval/instructions.tsv"))


@dataclass
class Check:
    id: str
    family: Family
    seed: int
    verdict: str
    length: int
    seconds: float
    detail: str


def check_file(path: Path, seeds: list[int], only: set[str], time_limit: float) -> list[Check]:
    suite = read_suite(path)
    out = []
    for seed in seeds:
        templates = load_templates(suite, seed=seed)
        for row in suite.rows:
            if only and row.id not in only:
                continue
            problem = check_row(suite, row, templates[row.scene])
            init = {(a.predicate, *a.args) for a in problem.init}
            start = time.perf_counter()
            if goal_scores(problem, init)[0]:
                verdict, length, detail = "holds-initially", 0, "the goal already holds in the initial state"
            else:
                plan = tamp.plan(problem, "bfs", seed=0, time_limit=time_limit)
                verdict, length = judge(problem, plan).verdict.value, len(plan.steps)
                detail = " ".join(map(str, plan.steps)) if plan.solved else plan.reason
            check = Check(row.id, row.family, seed, verdict, length, round(time.perf_counter() - start, 2), detail)
            print(f"{path.parent.parent.name:9s} {check.id:6s} seed {seed} {verdict:16s} {length:3d} {check.seconds:6.2f}s  {detail[:160]}",
                  flush=True)  # fmt: skip
            out.append(check)
    return out


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("suites", nargs="*", type=Path, default=SUITES, help="suite files (default domains/*/eval/instructions.tsv)")
    parser.add_argument("--seeds", type=int, default=1, help="scene seeds 0..N-1 (default 1)")
    parser.add_argument("--only", default="", help="comma-separated row ids")
    parser.add_argument("--time-limit", type=float, default=60.0, help="bfs time limit per row (default 60 s)")
    args = parser.parse_args(argv)
    only = {s for s in args.only.split(",") if s}
    checks: list[Check] = []
    for path in args.suites:
        try:
            checks += check_file(path, list(range(args.seeds)), only, args.time_limit)
        except tamp.TampError as err:
            print(err.render(), file=sys.stderr)
            return 2
    failed = [c for c in checks if c.verdict != Verdict.SUCCESS.value]
    print("\nper family (rows x seeds passed / checked):")
    for family in Family:
        mine = [c for c in checks if c.family is family]
        print(f"  {family.value:13s} {sum(c.verdict == 'success' for c in mine):3d} / {len(mine)}")
    print(f"  {'all':13s} {len(checks) - len(failed):3d} / {len(checks)}")
    for c in failed:
        print(f"FAILED {c.id} seed {c.seed}: {c.verdict}: {c.detail[:200]}")
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main())
