"""Learned predicates (issue 12, item 4) against the target: >= 97 % held-out accuracy per predicate.

Part 1: scenes from seeds that no training run used (default 7000 on; the committed
checkpoints were trained on seeds from 1000 and evaluated on seeds from 5000), made as the
training data is (:mod:`tamp.learned.predicates.data`: the sampled scene, states along a bfs plan,
rearranged scenes) but with every ground atom of every state kept (no balancing of the
negatives), each classified by the committed checkpoint of its domain
(``domains/*/learned/predicates``): accuracy, balanced accuracy (the mean of the two
classes' recalls: an ``under`` classifier that always answers no scores ~0.5 on it, while
its accuracy is the share of negatives) and the confusion matrix per domain and predicate.
The target is met when both reach 97 %.

Part 2: Observe(predicates="learned") on executed plans: ``tamp.execute`` (Algorithm 1 in
physics, bfs, no faults) on every problem with a scene x ``--runs`` seeds, its Observe()
reading the learned predicates (the learned state drives the run; ``tamp.execute`` has no
option for it yet, so the benchmark hands Algorithm 1 that observe): the disagreements
with the geometric classifiers over the atoms decided, per predicate, and the runs' success.

    python benchmarks/learned_predicates.py
    python benchmarks/learned_predicates.py --quick     # 1 held-out seed, 1 problem per domain executed

Exit 0 when every predicate reaches the target in part 1, 1 otherwise, 2 when a checkpoint is missing.
"""

from __future__ import annotations

import argparse
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

TARGET = 0.97


def part1(domains: list[Path], seeds: list[int], data_root: Path) -> tuple[bool, list[str]]:
    import numpy as np

    from tamp.learned.predicates.data import KINDS, Split, build, load
    from tamp.learned.predicates.perceive import load_checkpoint
    from tamp.learned.predicates.cli import checkpoint_dir
    from tamp.learned.predicates.train import evaluate, held_out_metrics, metrics_table

    ok, lines = True, []
    for domain_dir in domains:
        learned = load_checkpoint(checkpoint_dir(domain_dir))
        data = data_root / domain_dir.name
        start = time.perf_counter()
        build([domain_dir], data, [], seeds, resume=True, command=f"benchmarks/learned_predicates.py seeds {seeds}",
              balance=False)  # fmt: skip
        _, splits = load(data)
        metrics = held_out_metrics(learned, splits)
        print(f"\n{domain_dir.name}: held-out seeds {seeds[0]}-{seeds[-1]} ({time.perf_counter() - start:.0f} s), "
              f"checkpoint {checkpoint_dir(domain_dir).relative_to(ROOT)}")  # fmt: skip
        print(metrics_table(metrics, train=False))
        for name, split in splits["held_out"].items():  # where the errors are: by kind of state
            parts = []
            for k, kind in enumerate(KINDS):
                mask = split.kind == k
                if mask.any():
                    part = Split(split.points[mask], split.segments[mask], split.label[mask], split.seeds)
                    accuracy, matrix = evaluate(learned.model(name), part)
                    parts.append(f"{kind} {accuracy:.4f} ({matrix[0][1]} FP, {matrix[1][0]} FN of {int(mask.sum())})")
            print(f"  {name:<7} by state: " + ", ".join(parts))
        for m in metrics.values():
            met = m.accuracy >= TARGET and m.balanced_accuracy >= TARGET
            ok &= met
            (tn, fp), (fn, tp) = m.confusion
            lines.append(f"{domain_dir.name:<9} {m.predicate:<7} accuracy {m.accuracy:.4f}, balanced "
                         f"{m.balanced_accuracy:.4f} ({'met' if met else 'MISSED'}) on {m.held_out} atoms; "
                         f"confusion [[TN {tn}, FP {fp}], [FN {fn}, TP {tp}]]")  # fmt: skip
    return ok, lines


def part2(domains: list[Path], seeds: list[int], quick: bool) -> None:
    """Execute with the learned predicates driving Observe() (``tamp.execute(predicates="learned")``)."""
    import tamp
    from tamp.learned.predicates.data import ground, learned_predicates

    decided: dict[str, int] = {}
    differ: dict[str, int] = {}
    examples: list[str] = []
    runs = ok = 0
    start = time.perf_counter()
    for domain_dir in domains:
        domain = tamp.load_domain(str(domain_dir / "domain.pddl"))
        paths = sorted(p for p in (domain_dir / "problems").glob("*.pddl") if "(:scene" in p.read_text())
        for path in paths[:1] if quick else paths:
            for seed in seeds:
                problem = tamp.load_problem(str(path), domain, seed=seed)
                result = tamp.execute(problem, "bfs", seed=seed, predicates="learned")
                runs += 1
                ok += bool(result.success)
                observations = sum(1 for e in result.trace if e.event == "observe")
                for predicate in learned_predicates(problem):  # the atoms each observation decides
                    n = len(ground(problem, problem.initial_scene, predicate))
                    decided[predicate.name] = decided.get(predicate.name, 0) + observations * n
                for atom, geometric, learned in result.disagreements:
                    name = atom.strip("()").split()[0]
                    differ[name] = differ.get(name, 0) + 1
                    if len(examples) < 8:
                        examples.append(f"  {problem.name} seed {seed}: {atom} geometric {geometric}, learned {learned}")
                print(f"  {domain_dir.name} {path.stem} seed {seed}: {'success' if result.success else result.reason}",
                      flush=True)  # fmt: skip
    total_decided, total_differ = sum(decided.values()), sum(differ.values())
    print(f"\nObserve(predicates=\"learned\") on {runs} executed runs ({time.perf_counter() - start:.0f} s): "
          f"{ok}/{runs} succeeded with the learned state driving them")  # fmt: skip
    for name in sorted(decided):
        n, d = decided[name], differ.get(name, 0)
        print(f"  {name:<7} {d} disagreements in {n} atoms decided ({d / max(n, 1):.2%})")
    rate = total_differ / max(total_decided, 1)
    print(f"  all     {total_differ} disagreements in {total_decided} atoms ({rate:.2%})")
    if examples:
        print("first disagreements:\n" + "\n".join(examples))


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--seeds", type=int, default=5, help="held-out seeds per problem file (default 5)")
    parser.add_argument("--seed", type=int, default=7000, help="first held-out seed (default 7000)")
    parser.add_argument("--runs", type=int, default=2, help="executed runs per problem (default 2)")
    parser.add_argument("--data", help="keep the held-out data in this folder (default: a temporary one)")
    parser.add_argument("--quick", action="store_true", help="1 held-out seed, 1 problem per domain executed")
    parser.add_argument("--no-execute", action="store_true", help="part 1 only")
    parser.add_argument("--domains", default="tableenv,blocks",
                        help="domain folders under domains/ (default tableenv,blocks)")  # fmt: skip
    parser.add_argument("--threads", type=int, default=1)
    args = parser.parse_args(argv)
    import torch

    torch.set_num_threads(args.threads)
    from tamp.errors import TampError

    seeds = list(range(args.seed, args.seed + (1 if args.quick else args.seeds)))
    domains = [ROOT / "domains" / name for name in args.domains.split(",")]
    try:
        with tempfile.TemporaryDirectory() as tmp:
            ok, lines = part1(domains, seeds, Path(args.data) if args.data else Path(tmp))
        if not args.no_execute:
            part2(domains, list(range(args.seed, args.seed + args.runs)), args.quick)
    except TampError as err:
        print(err.render(), file=sys.stderr)
        return 2
    print(f"\ntarget: >= {TARGET:.0%} held-out accuracy and balanced accuracy per predicate")
    print("\n".join(lines))
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main())
