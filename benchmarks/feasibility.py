"""Learned feasibility on TableEnv: held-out metrics, then planning with it against exact checks.

1. Trains the per-skill models (``tamp.learned.feasibility``; ``--samples`` labelled geometric checks) into
   a temporary folder, or loads ``--model DIR``, and prints the held-out metrics.
2. Runs the LLM planners on the six TableEnv tasks twice, in the same process: with exact
   geometric checks for every candidate (the default) and with the learned model for
   S_geo / p_affordance (exact verification kept for the successor scenes and the returned
   plan). ``text2motion`` is given the formal goal as its goal set (an oracle ablation:
   SmolLM2-135M rarely predicts a valid one, which would end the run before any S_geo is
   needed); ``saycan`` runs as in ``tamp plan``.
3. Prints success, planning time, geometric time, motion plans and IK calls per run, and the
   totals with exact / learned ratios.

    python benchmarks/feasibility.py                       # ~10 minutes on 2 cores
    python benchmarks/feasibility.py --model domains/tableenv/feasibility --tasks task4 task5
"""

from __future__ import annotations

import argparse
import os
import sys
import tempfile
import time
from pathlib import Path

os.environ.setdefault("OMP_WAIT_POLICY", "PASSIVE")  # see benchmarks/llm.py
ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

import tamp  # noqa: E402
import tamp.llm.planners  # noqa: E402,F401  (registers the LLM planners)
from tamp.grounding import ground  # noqa: E402
from tamp.learned.feasibility import affordance  # noqa: E402
from tamp.learned.feasibility.model import FeasibilityModel  # noqa: E402
from tamp.learned.feasibility.train import metrics_table, train_domain  # noqa: E402
from tamp.llm.backends.factory import make_backend  # noqa: E402

TABLEENV = ROOT / "domains" / "tableenv"


def oracle_goals(problem) -> list[list[str]]:
    """The formal goal as goal sets of atoms (``(on red rack)``), one per disjunct."""
    task = ground(problem)
    return [[task.fact_str(i) for i in g.pos] for g in task.goals]


def run(problem, planner: str, backend, seed: int, learned) -> dict:
    options = {"seed": seed, "backend": backend}
    if planner == "text2motion":
        # the search alone: shooting verifies whole plans exactly, which the learned S_geo would not rank
        options.update(goals=oracle_goals(problem), max_steps=8, top_k=3, beam=1, shooting="none")
        if learned is not None:
            options["feasibility"] = learned
    elif learned is not None:
        options["affordance"] = learned
    started = time.perf_counter()
    plan = tamp.plan(problem, planner, **options)
    geo = plan.stats.get("geometry", {})
    return {"solved": plan.solved, "length": len(plan) if plan.solved else None,
            "seconds": time.perf_counter() - started, "geo_seconds": geo.get("seconds", 0.0),
            "motion_plans": geo.get("motion_plans", 0), "ik_calls": geo.get("ik_calls", 0),
            "llm_calls": plan.stats["llm"]["calls"], "reason": plan.reason}  # fmt: skip


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--samples", type=int, default=1500, help="labelled checks to train on (default 1500)")
    parser.add_argument("--model", metavar="DIR", help="a trained model folder instead of training one")
    parser.add_argument("--tasks", nargs="+", default=None, help="task name prefixes (default: all six)")
    parser.add_argument("--planners", default="text2motion,saycan")
    parser.add_argument("--seed", type=int, default=0)
    args = parser.parse_args(argv)

    with tempfile.TemporaryDirectory() as tmp:
        if args.model:
            model = FeasibilityModel.load(args.model)
            print(f"== model {args.model} ==")
            metrics = {k: v["metrics"] for k, v in model.metadata.get("skills", {}).items() if "metrics" in v}
        else:
            print(f"== training on {args.samples} labelled checks ==")
            model, metrics, _ = train_domain(TABLEENV, samples=args.samples, seed=args.seed, out=tmp, progress=False)
            meta = model.metadata
            print(f"data {meta['data_seconds']} s, total {meta['seconds']} s")
        print(metrics_table(metrics))
    learned = affordance(model)

    domain = tamp.load_domain(str(TABLEENV / "domain.pddl"))
    paths = sorted((TABLEENV / "problems").glob("*.pddl"))
    if args.tasks:
        paths = [p for p in paths if any(p.stem.startswith(t) for t in args.tasks)]
    backend = make_backend("local")
    planners = [p.strip() for p in args.planners.split(",") if p.strip()]
    print(f"\n== planning, seed {args.seed}: exact checks vs learned S_geo / p_affordance ==")
    head = (f"{'planner':<12} {'task':<24} {'S_geo':<8} {'solved':>6} {'length':>6} {'time s':>7} {'geo s':>6} "
            f"{'motion plans':>12} {'IK calls':>8}")  # fmt: skip
    print(head + "\n" + "-" * len(head))
    totals: dict[tuple[str, str], dict[str, float]] = {}
    for planner in planners:
        for path in paths:
            problem = tamp.load_problem(str(path), domain, seed=args.seed)
            for variant, fn in (("exact", None), ("learned", learned)):
                r = run(problem, planner, backend, args.seed, fn)
                t = totals.setdefault((planner, variant), {"solved": 0, "seconds": 0.0, "geo_seconds": 0.0,
                                                           "motion_plans": 0, "ik_calls": 0})  # fmt: skip
                for key in t:
                    t[key] += r[key]
                print(f"{planner:<12} {path.stem:<24} {variant:<8} {'yes' if r['solved'] else 'no':>6} "
                      f"{r['length'] if r['length'] is not None else '-':>6} {r['seconds']:>7.1f} "
                      f"{r['geo_seconds']:>6.1f} {r['motion_plans']:>12} {r['ik_calls']:>8}", flush=True)  # fmt: skip
    print("\n== totals (exact / learned) ==")
    for planner in planners:
        e, lrn = totals[planner, "exact"], totals[planner, "learned"]
        print(f"{planner:<12} solved {e['solved']:.0f} / {lrn['solved']:.0f} of {len(paths)}; "
              f"time {e['seconds']:.1f} / {lrn['seconds']:.1f} s ({e['seconds'] / max(lrn['seconds'], 1e-9):.2f}x); "
              f"geometry {e['geo_seconds']:.1f} / {lrn['geo_seconds']:.1f} s; "
              f"motion plans {e['motion_plans']:.0f} / {lrn['motion_plans']:.0f}")  # fmt: skip
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
