"""``tamp train-feasibility DOMAIN_DIR [--samples N] [--seed S] [--out DIR] [--epochs E]``.

Prints progress on stderr and the per-skill held-out metrics on stdout; saves the model to
``--out`` (default ``DOMAIN_DIR/feasibility/``: ``feasibility.json`` + ``<skill>.pt``).
Exit 0 when a model was saved, 2 on bad input.
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

from tamp.cli_parser import EXIT_INPUT, EXIT_OK, Parser, input_error


def add_arguments(p: argparse.ArgumentParser) -> None:
    p.add_argument("domain_dir", metavar="DOMAIN_DIR", help="a folder with domain.pddl and problems/*.pddl (with scenes)")
    p.add_argument("--samples", type=int, default=300, metavar="N", help="labelled geometric checks to run (default 300)")
    p.add_argument("--seed", type=int, default=0, metavar="S")
    p.add_argument("--epochs", type=int, default=300, metavar="E", help="full-batch training epochs per skill (default 300)")
    p.add_argument("--out", metavar="DIR", help="where to save the model (default DOMAIN_DIR/feasibility)")


def register(subparsers) -> argparse.ArgumentParser:
    """Add ``train-feasibility`` to the ``tamp`` command's subparsers (sets ``func``)."""
    p = subparsers.add_parser("train-feasibility", help="learn per-skill geometric feasibility from sampled scenes")
    add_arguments(p)
    p.set_defaults(func=command)
    return p


def command(args) -> int:
    from tamp.errors import TampError

    if not Path(args.domain_dir).is_dir():
        return input_error(f"{args.domain_dir}: not a folder")
    if args.samples < 1 or args.epochs < 1:
        return input_error("--samples and --epochs must be positive")
    from tamp.learned.feasibility.train import metrics_table, train_domain

    try:
        model, metrics, target = train_domain(args.domain_dir, args.samples, args.seed, args.epochs, args.out)
    except TampError as err:
        print(err.render(), file=sys.stderr)
        return EXIT_INPUT
    print(metrics_table(metrics))
    meta = model.metadata
    print(f"saved {target}/feasibility.json and {len(metrics)} checkpoints "
          f"({meta['samples']} examples, data {meta['data_seconds']} s, total {meta['seconds']} s)")
    return EXIT_OK


def main(argv: list[str] | None = None) -> int:
    parser = Parser(prog="tamp train-feasibility", description="Learn per-skill geometric feasibility.")
    add_arguments(parser)
    return command(parser.parse_args(argv))


if __name__ == "__main__":
    sys.exit(main())
