"""Learned skills against issue 12's targets: execution with the learned π and f_T vs the planned motion.

For each problem x seed (0..N-1, never a demonstration seed) the task is executed in
PyBullet physics with Algorithm 1 (``tamp.execute``, bfs plans, no faults) three ways: the
hand-designed skills (planned motion, hand-written f_T), the learned policies behind their
safety layer (:func:`tamp.learned.skills.policy.use_learned`), and the learned policies with
the learned termination conditions. Prints per variant the execution success, the
learned π's fallback rate (ticks where the safety layer commanded the planned motion
instead, over all learned-policy ticks), and for the learned f_T how many skill runs it
ended before the hand-written f_T would have (false-early) and how many it never ended
(the hand-written timeout then failed the skill). Then the checkpoint's own held-out
termination metrics (per tick, from ``tamp train-skills``).

    python benchmarks/learned.py                                  # the blocks towers x 10 seeds
    python benchmarks/learned.py --checkpoint DIR --problems 'tower3' --seeds 3

Targets (printed, met or missed; the exit status does not depend on them): learned π
>= 80 % execution success, termination >= 95 % accuracy. Exit 1 only when a run crashed.
"""

from __future__ import annotations

import argparse
import contextlib
import sys
import time
import traceback
from dataclasses import dataclass, field
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

CHECKPOINT = ROOT / "domains" / "blocks" / "learned" / "skills"
VARIANTS = ("planned", "learned-pi", "learned-pi+fT")
TARGETS = {"success": 0.80, "termination": 0.95}


@dataclass
class Run:
    problem: str
    seed: int
    variant: str
    success: bool = False
    status: str = ""
    reason: str = ""
    skills: int = 0
    retrials: int = 0
    replans: int = 0
    wall_time: float = 0.0
    counts: dict = field(default_factory=dict)  # summed learned_* / fallback* counters of the skills
    error: str = ""


def run_one(problem_path: Path, seed: int, variant: str, checkpoint: Path, time_limit: float) -> Run:
    import tamp
    from tamp.learned.skills.policy import use_learned

    out = Run(problem_path.stem, seed, variant)
    try:
        problem = tamp.load_problem(str(problem_path), tamp.load_domain(str(problem_path.parent.parent / "domain.pddl")),
                                    seed=seed)  # fmt: skip
        skills = contextlib.nullcontext() if variant == "planned" else use_learned(checkpoint, termination=variant.endswith("fT"))
        start = time.perf_counter()
        with skills:
            result = tamp.execute(problem, "bfs", seed=seed, time_limit=time_limit)
        out.wall_time = time.perf_counter() - start
        out.success, out.status, out.reason = result.success, str(result.status), result.reason
        out.skills, out.retrials, out.replans = result.skills_executed, result.retrials, result.replans
        for event in (e for e in result.trace if e.event == "skill"):
            for key, value in event.learned.items():
                out.counts[key] = out.counts.get(key, 0) + value
            out.counts["ft_runs"] = out.counts.get("ft_runs", 0) + ("learned_ft_ticks" in event.learned)
    except Exception as exc:  # a crash is reported, never hidden
        out.error = f"{type(exc).__name__}: {exc}"
        traceback.print_exc(file=sys.stderr)
    return out


def summary(runs: list[Run], metadata: dict) -> list[tuple[str, bool]]:
    met: list[tuple[str, bool]] = []
    print(f"{'variant':<16} {'success':>9} {'runs':>5} {'fallback rate':>14} {'f_T early':>10} {'f_T never':>10} {'median s':>9}")
    for variant in VARIANTS:
        mine = [r for r in runs if r.variant == variant]
        if not mine:
            continue
        rate = sum(r.success for r in mine) / len(mine)
        total = lambda key: sum(r.counts.get(key, 0) for r in mine)  # noqa: E731
        ticks = total("learned_ticks") + total("fallbacks")
        fallback = f"{total('fallbacks') / ticks:.2%}" if ticks else "-"
        ft_runs = total("ft_runs")
        early = f"{total('learned_ft_early')}/{ft_runs}" if ft_runs else "-"
        never = f"{ft_runs - total('learned_ft_ended')}/{ft_runs}" if ft_runs else "-"
        median = sorted(r.wall_time for r in mine)[len(mine) // 2]
        print(f"{variant:<16} {rate:>9.1%} {len(mine):>5} {fallback:>14} {early:>10} {never:>10} {median:>9.2f}")
        if ticks:
            reasons = ", ".join(f"{why} {total('fallback_' + why) / ticks:.2%}" for why in ("jump", "collision", "limits", "settle"))
            print(f"{'':<16} fallbacks by reason (of all learned-policy ticks): {reasons}")
        if variant != "planned":
            met.append((f"{variant} execution success {rate:.1%} >= {TARGETS['success']:.0%}", rate >= TARGETS["success"]))
    print("\nper problem (success: planned / learned π / learned π + f_T):")
    for problem in sorted({r.problem for r in runs}):
        cells = []
        for variant in VARIANTS:
            mine = [r for r in runs if r.problem == problem and r.variant == variant]
            cells.append(f"{sum(r.success for r in mine)}/{len(mine)}")
        print(f"  {problem:<12} " + " / ".join(cells))
    metrics = metadata.get("metrics") or {}
    if metrics:
        print("\ncheckpoint's held-out termination (per tick; false-early: ticks before the end window called ended):")
        for skill, m in sorted(metrics.items()):
            acc = m.get("termination_accuracy")
            early = m.get("false_early_rate")
            print(f"  {skill:<8} accuracy {acc:.2%}, false-early {early:.2%}" if acc is not None else f"  {skill}: -")
            if acc is not None:
                met.append((f"{skill} termination accuracy {acc:.2%} >= {TARGETS['termination']:.0%}",
                            acc >= TARGETS["termination"]))  # fmt: skip
    return met


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--checkpoint", default=str(CHECKPOINT), help=f"learned skills folder (default {CHECKPOINT.relative_to(ROOT)})")
    ap.add_argument("--domain", default=str(ROOT / "domains" / "blocks"), help="the checkpoint's domain folder (default domains/blocks)")
    ap.add_argument("--problems", default="tower*", help="problem stems (glob) of the checkpoint's domain (default tower*)")
    ap.add_argument("--seeds", type=int, default=10, help="seeds 0..N-1 (default 10)")
    ap.add_argument("--variants", default=",".join(VARIANTS), help=f"comma-separated, of {', '.join(VARIANTS)}")
    ap.add_argument("--time-limit", type=float, default=120.0, help="wall s per execution (default 120)")
    args = ap.parse_args(argv)

    import torch

    torch.set_num_threads(1)
    from tamp.errors import TampError
    from tamp.learned.skills.model import LearnedSkills

    checkpoint = Path(args.checkpoint)
    try:
        learned = LearnedSkills.load(checkpoint)
    except TampError as err:
        print(f"error: {err}", file=sys.stderr)
        return 2
    domain_dir = Path(args.domain)
    problems = sorted(p for p in (domain_dir / "problems").glob(f"{args.problems}.pddl") if "(:scene" in p.read_text())
    variants = [v for v in args.variants.split(",") if v]
    if not problems or any(v not in VARIANTS for v in variants):
        print(f"error: no scene problems match {args.problems!r} in {domain_dir}, or an unknown variant", file=sys.stderr)
        return 2
    runs: list[Run] = []
    start = time.perf_counter()
    for path in problems:
        for seed in range(args.seeds):
            for variant in variants:
                r = run_one(path, seed, variant, checkpoint, args.time_limit)
                runs.append(r)
                print(f"  {path.stem} seed {seed} {variant}: {'ok' if r.success else r.status} "
                      f"({r.wall_time:.1f} s){' ' + r.reason[:120] if not r.success else ''}{r.error}",
                      file=sys.stderr, flush=True)  # fmt: skip
    print(f"\n{len(runs)} executions in {time.perf_counter() - start:.0f} s, checkpoint {checkpoint}\n")
    for text, ok in summary(runs, learned.metadata):
        print(f"{'met   ' if ok else 'MISSED'} {text}")
    errors = [r for r in runs if r.error]
    return 1 if errors else 0


if __name__ == "__main__":
    sys.exit(main())
