"""``tamp demos DOMAIN_DIR --episodes N [--out DIR] [--seed S] [--resume] [--point-clouds] [--problems GLOB]``
and ``tamp train-skills DOMAIN_DIR [--demos DIR] [--epochs E] [--out DIR] [--seed S] [--evaluate]``.

``demos`` records expert trajectories (verified plans executed in physics), one line per
episode on stderr; ``train-skills`` fits per-skill policies and termination classifiers to
them and prints held-out metrics on stdout (``--evaluate``: of a saved checkpoint, no training).
Exit 0 on success, 1 when no episode succeeded (demos), 2 on bad input. numpy, PyBullet and
torch load only when a command runs.
"""

from __future__ import annotations

import argparse
import sys

from tamp.cli_parser import EXIT_FAIL, EXIT_INPUT, EXIT_OK, command_line, input_error


def register(subparsers) -> None:
    """Add ``demos`` and ``train-skills`` to the ``tamp`` command's subparsers."""
    register_demos(subparsers)
    register_train(subparsers)


def register_demos(subparsers) -> argparse.ArgumentParser:
    """Add ``demos`` to the ``tamp`` command's subparsers (sets ``func``)."""
    p = subparsers.add_parser("demos", help="record expert demonstrations: verified plans executed in physics")
    p.add_argument("domain_dir", metavar="DOMAIN_DIR", help="a folder with domain.pddl and problems/*.pddl")
    p.add_argument("--episodes", type=int, required=True, metavar="N")
    p.add_argument("--out", metavar="DIR", help="where to write the episodes (default DOMAIN_DIR/demos)")
    p.add_argument("--seed", type=int, default=1000, metavar="S", help="episode i uses seed S+i (default 1000; >= 10)")
    p.add_argument("--resume", action="store_true", help="keep the episodes already written in --out")
    p.add_argument("--point-clouds", action="store_true", help="depth point clouds at each skill's start and end")
    p.add_argument("--problems", default="*", metavar="GLOB", help="problem file names (stems) to use (default all)")
    p.set_defaults(func=demos_command)
    return p


def demos_command(args) -> int:
    from tamp.errors import TampError
    from tamp.learned.skills.demos import record

    line = command_line(["tamp", "demos", args.domain_dir], args, ["episodes", "out", "seed", "resume", "point_clouds", "problems"])
    try:
        manifest = record(args.domain_dir, args.episodes, args.out, args.seed, args.resume, args.point_clouds,
                          args.problems, line)  # fmt: skip
    except TampError as err:
        print(err.render(), file=sys.stderr)
        return EXIT_INPUT
    ok = sum(e["success"] for e in manifest["episodes"])
    ticks = sum(e["ticks"] for e in manifest["episodes"] if e["success"])
    print(f"{ok}/{len(manifest['episodes'])} episodes succeeded, {ticks} ticks, skills {', '.join(manifest['skills'])}")
    return EXIT_OK if ok else EXIT_FAIL


def register_train(subparsers) -> argparse.ArgumentParser:
    """Add ``train-skills`` to the ``tamp`` command's subparsers (sets ``func``)."""
    p = subparsers.add_parser("train-skills", help="learn per-skill policies and termination classifiers from demos")
    p.add_argument("domain_dir", metavar="DOMAIN_DIR")
    p.add_argument("--demos", metavar="DIR", help="recorded demonstrations (default DOMAIN_DIR/demos)")
    p.add_argument("--epochs", type=int, default=200, metavar="E", help="training epochs per skill (default 200)")
    p.add_argument("--out", metavar="DIR", help="where to save the checkpoints (default DOMAIN_DIR/learned/skills, "
                   "where compare --skills learned reads them)")
    p.add_argument("--seed", type=int, default=0, metavar="S", help="initialisation and shuffling seed")
    p.add_argument("--evaluate", action="store_true",
                   help="train nothing: evaluate the checkpoint in --out on the demos' held-out episodes")  # fmt: skip
    p.set_defaults(func=train_command)
    return p


def train_command(args) -> int:
    from tamp.errors import TampError

    if args.epochs < 1:
        return input_error("--epochs must be positive")
    from tamp.learned.skills.train import evaluate_checkpoint, metrics_table, train_skills

    if args.evaluate:
        from pathlib import Path

        root = Path(args.domain_dir)
        try:
            metrics = evaluate_checkpoint(args.out or root / "learned" / "skills", args.demos or root / "demos")
        except TampError as err:
            print(err.render(), file=sys.stderr)
            return EXIT_INPUT
        print(metrics_table(metrics))
        return EXIT_OK
    line = command_line(["tamp", "train-skills", args.domain_dir], args, ["demos", "epochs", "out", "seed"])
    try:
        report = train_skills(args.domain_dir, args.demos, args.epochs, args.out, args.seed, line)
    except TampError as err:
        print(err.render(), file=sys.stderr)
        return EXIT_INPUT
    print(metrics_table(report.metrics))
    unseen = [name for name in report.skills if name not in report.metrics]
    if unseen:
        print(f"no held-out runs (trained, not evaluated): {', '.join(unseen)}")
    print(f"saved {report.out} ({report.bytes} bytes, {report.seconds:.1f} s)")
    return EXIT_OK
