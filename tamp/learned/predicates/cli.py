"""``tamp train-predicates DOMAIN_DIR... [--data DIR] [--out DIR] [--steps N] [--threads T] [--seeds N]
[--held-out N] [--seed S] [--held-out-seed S] [--problems GLOB] [--resume] [--evaluate]``.

Makes the labelled point-cloud data of the domains (:mod:`tamp.learned.predicates.data`; one
progress line per scene set on stderr; ``--resume`` keeps the scene sets already made in
``--data``), trains one classifier per learned predicate (:mod:`tamp.learned.predicates.train`) and
prints the held-out accuracy and confusion matrix per predicate on stdout.
``--evaluate``: train nothing, evaluate the checkpoint in ``--out`` on the data's held-out
split. Exit 0 on success, 2 on bad input (a one-line error, never a traceback). numpy,
PyBullet and torch load only when the command runs.

Registered by :func:`register` (as ``tamp.learned.skills.cli``'s commands are); also runs as
``python -m tamp.learned.predicates``.
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

from tamp.cli_parser import EXIT_INPUT, EXIT_OK, Parser, command_line, input_error

DEFAULT_SEEDS = 20
DEFAULT_HELD_OUT = 6
TRAIN_SEED = 1000
HELD_OUT_SEED = 5000
STEPS = 2000  # as tamp.learned.predicates.train.STEPS (not imported here: torch loads only when a command runs)


def checkpoint_dir(domain_dir: str | Path) -> Path:
    """Where a domain's learned predicates live (and Observe looks for them)."""
    return Path(domain_dir) / "learned" / "predicates"


def _command_line(args: argparse.Namespace) -> str:
    return command_line(["tamp", "train-predicates", *args.domain_dirs], args,
                        ["data", "out", "steps", "threads", "seeds", "held_out", "seed", "held_out_seed", "problems",
                         "resume", "evaluate"])  # fmt: skip


def register(subparsers) -> argparse.ArgumentParser:
    """Add ``train-predicates`` to the ``tamp`` command's subparsers (sets ``func``)."""
    p = subparsers.add_parser("train-predicates", help="learn point-cloud classifiers of on/inhand/under, "
                                                       "labelled by the geometric ones")  # fmt: skip
    p.add_argument("domain_dirs", nargs="+", metavar="DOMAIN_DIR", help="folders with domain.pddl and problems/*.pddl")
    p.add_argument("--data", metavar="DIR", help="where the labelled data is made (default out/predicate-data/NAME)")
    p.add_argument("--out", metavar="DIR", help="checkpoint folder (default DOMAIN_DIR/learned/predicates, the first)")
    p.add_argument("--steps", type=int, default=STEPS, metavar="N", help=f"Adam steps per predicate (default {STEPS})")
    p.add_argument("--threads", type=int, default=1, metavar="T", help="torch threads (default 1)")
    p.add_argument("--seeds", type=int, default=DEFAULT_SEEDS, metavar="N",
                   help=f"training seeds per problem file (default {DEFAULT_SEEDS})")  # fmt: skip
    p.add_argument("--held-out", type=int, default=DEFAULT_HELD_OUT, metavar="N",
                   help=f"held-out seeds per problem file (default {DEFAULT_HELD_OUT})")  # fmt: skip
    p.add_argument("--seed", type=int, default=TRAIN_SEED, metavar="S",
                   help=f"first training seed (default {TRAIN_SEED}); also seeds the networks")  # fmt: skip
    p.add_argument("--held-out-seed", type=int, default=HELD_OUT_SEED, metavar="S",
                   help=f"first held-out seed (default {HELD_OUT_SEED}); the ranges must not overlap")  # fmt: skip
    p.add_argument("--problems", default="*", metavar="GLOB", help="problem file names (stems) to use (default all)")
    p.add_argument("--resume", action="store_true", help="keep the scene sets already made in --data")
    p.add_argument("--evaluate", action="store_true",
                   help="train nothing: evaluate the checkpoint in --out on the data's held-out split")  # fmt: skip
    p.set_defaults(func=train_command)
    return p


def train_command(args) -> int:
    for name in ("steps", "threads", "seeds", "held_out"):
        if getattr(args, name) < 1:
            return input_error(f"--{name.replace('_', '-')} must be positive")
    from tamp.errors import TampError

    out = Path(args.out) if args.out else checkpoint_dir(args.domain_dirs[0])
    name = "+".join(Path(d).name for d in args.domain_dirs)
    data = Path(args.data) if args.data else Path("out") / "predicate-data" / name
    try:
        import torch

        torch.set_num_threads(args.threads)
        from tamp.learned.predicates.data import build, load
        from tamp.learned.predicates.model import LearnedPredicates
        from tamp.learned.predicates.train import held_out_metrics, metrics_table, train_predicates

        learned = LearnedPredicates.load(out) if args.evaluate else None  # a missing checkpoint before any work
        train_seeds = list(range(args.seed, args.seed + args.seeds))
        held_seeds = list(range(args.held_out_seed, args.held_out_seed + args.held_out))
        manifest = build(args.domain_dirs, data, train_seeds, held_seeds, args.resume, args.problems,
                         _command_line(args))  # fmt: skip
        print(f"data: {data} ({len(manifest['sets'])} scene sets)", file=sys.stderr)
        if learned is not None:
            _, splits = load(data)
            metrics = held_out_metrics(learned, splits)
            print(metrics_table(metrics, train=False))
            return EXIT_OK
        report = train_predicates(args.domain_dirs, data, out, args.steps, args.seed, args.threads, _command_line(args),
                                  log=sys.stderr)  # fmt: skip
    except TampError as err:
        print(err.render(), file=sys.stderr)
        return EXIT_INPUT
    print(metrics_table(report.metrics))
    print(f"saved {report.out} ({report.bytes} bytes, {report.seconds:.1f} s)")
    return EXIT_OK


def main(argv: list[str] | None = None) -> int:
    """``python -m tamp.learned.predicates ARGS``: the ``train-predicates`` command alone."""
    parser = Parser(prog="tamp", description="Learned predicate classifiers on point clouds.")
    sub = parser.add_subparsers(dest="command", required=True, parser_class=Parser)
    register(sub)
    args = parser.parse_args(argv)
    return args.func(args)
