"""``tamp compare (PROBLEM... | --suite FILE) --planners bfs,saycan,text2motion,hierarchical --seeds N
[--workers W] [--backend process|ray [--address ADDR]] [--retries N] [--resume] [--out DIR]
[--time-limit S] [--domain DOMAIN]``.

Runs every planner on every problem with seeds 0..N-1 in W worker processes (a progress line
on stderr naming the running jobs when it is a terminal, else a line per finished run),
prints the table per planner x problem, and writes
``results.csv`` (one row per run), ``results.md`` and ``results.png`` into ``--out`` (default ``compare-out/``). A
planner's failure (unknown planner, crash) is a failed run with its message. Exit 0 when
the runs completed, whatever their success; 2 on bad input.

``--suite FILE`` runs an instruction suite (:mod:`tamp.compare.suite`) instead: each row's
scene with its instruction and formal goal; it prints success per planner x instruction
family and also writes ``families.csv``. A bad row is bad input (``FILE:LINE:COL``).

``--backend ray`` runs the same jobs as Ray tasks (:mod:`tamp.compare.backends`): on a local
cluster of W CPUs, or on the running one at ``--address``. A job whose worker dies is run
again up to ``--retries`` times, then written as an ``error`` row. Rows are appended to
``results.csv`` as runs finish; ``--resume`` keeps the rows already there and runs only the
missing (problem or instruction, planner, seed) runs (:mod:`tamp.compare.stream`).
"""

from __future__ import annotations

import argparse
import dataclasses
import sys
from pathlib import Path

from tamp.cli_parser import EXIT_INPUT, EXIT_OK, Parser, input_error
from tamp.compare.backends import BACKENDS, BackendUnavailable
DEFAULT_PLANNERS = "bfs,saycan,text2motion,hierarchical,llmp"


def add_arguments(p: argparse.ArgumentParser) -> None:
    p.add_argument("problems", nargs="*", metavar="PROBLEM", help="problem files (domain.pddl beside them or one folder up)")
    p.add_argument("--suite", metavar="FILE", help="an instruction suite (TSV: id, family, scene, instruction, goal) instead of problems")
    p.add_argument("--planners", default=DEFAULT_PLANNERS, help=f"comma-separated planner names (default {DEFAULT_PLANNERS})")
    p.add_argument("--seeds", type=int, default=3, metavar="N", help="seeds 0..N-1 per problem and planner (default 3)")
    p.add_argument("--workers", type=int, default=1, metavar="W", help="worker processes, or a local Ray cluster's CPUs (default 1)")
    p.add_argument("--backend", choices=list(BACKENDS), default="process",
                   help="where runs run: local worker processes or Ray tasks (default process; ray needs pip install ray)")  # fmt: skip
    p.add_argument("--address", metavar="ADDR", help="with --backend ray: the running Ray cluster to use (auto, ray://HOST:10001)")
    p.add_argument("--retries", type=int, default=2, metavar="N", help="runs again a job whose worker died, up to N times (default 2)")
    p.add_argument("--resume", action="store_true", help="keep the runs already in DIR/results.csv and run only the others")
    p.add_argument("--out", default="compare-out", metavar="DIR", help="output folder (default compare-out/)")
    p.add_argument("--time-limit", type=float, default=None, metavar="S", help="time limit per run, passed to the planner")
    p.add_argument("--domain", metavar="DOMAIN", help="domain file for all problems (default: found beside each problem)")
    p.add_argument("--execute", action="store_true",
                   help="also execute each plan closed-loop in PyBullet physics: execution success beside plan success")
    p.add_argument("--skills", default="planned", metavar="LIST",
                   help="with --execute, comma-separated skill variants, each its own rows: planned (hand-designed), "
                        "learned (learned π), learned-ft (learned π and f_T; from DOMAIN_FOLDER/learned/skills); default planned")
    p.add_argument("--predicates", default="geometric", metavar="LIST",
                   help="with --execute, comma-separated: geometric (the classifiers) and/or learned (the point-cloud "
                        "classifiers of DOMAIN_FOLDER/learned/predicates) for Observe(), each its own rows; default geometric")


def register(subparsers) -> argparse.ArgumentParser:
    """Add ``compare`` to the ``tamp`` command's subparsers (sets ``func``)."""
    p = subparsers.add_parser("compare", help="run planners on problems and seeds, tabulate and plot success")
    add_arguments(p)
    p.set_defaults(func=command)
    return p


def command(args) -> int:
    import tamp
    from tamp.compare.report import table, write_all
    from tamp.compare.runner import find_domain, jobs_for

    planners = [p.strip() for p in args.planners.split(",") if p.strip()]
    if not planners:
        return input_error("--planners names no planner")
    if args.seeds < 1:
        return input_error("--seeds must be at least 1")
    if args.workers < 1:
        return input_error("--workers must be at least 1")
    if args.retries < 0:
        return input_error("--retries must be at least 0")
    if args.address and args.backend != "ray":
        return input_error("--address needs --backend ray")
    try:  # before any problem loads: a missing optional package is set-up, not N failed runs
        BACKENDS[args.backend].check()
    except BackendUnavailable as exc:
        return input_error(str(exc))
    if args.time_limit is not None and args.time_limit <= 0:
        return input_error("--time-limit must be positive")
    if args.domain is not None and not Path(args.domain).is_file():
        return input_error(f"{args.domain}: no such domain file")
    if bool(args.problems) == bool(args.suite):
        return input_error("give problem files or --suite FILE (one of the two)")
    if args.suite:
        return _suite(args, planners)
    domains = {}
    for path in args.problems:
        if not Path(path).is_file():
            return input_error(f"{path}: no such problem file")
        domain_path = args.domain or find_domain(path)
        if domain_path is None:
            return input_error(f"{path}: no domain.pddl beside it or one folder up (use --domain)")
        try:  # load once here, so a broken file is bad input rather than N failed runs
            if str(domain_path) not in domains:
                domains[str(domain_path)] = tamp.load_domain(str(domain_path))
            tamp.load_problem(path, domains[str(domain_path)], seed=0)
        except tamp.TampError as err:
            print(err.render(), file=sys.stderr)
            return EXIT_INPUT
    jobs = jobs_for(args.problems, planners, list(range(args.seeds)), args.time_limit, args.domain)
    rows = _sweep(args, jobs)
    if rows is None:
        return EXIT_INPUT
    summary, paths = write_all(rows, args.out)
    print(table(summary))
    for s in summary:
        for message in s["messages"]:
            print(f"{s['planner']} on {s['problem']}: {message}")
    print(f"wrote {paths['csv']}, {paths['md']}, {paths['png']}")
    return EXIT_OK


def _suite(args, planners: list[str]) -> int:
    import tamp
    from tamp.compare.report import family_table, summarize_families, write_all
    from tamp.compare.suite import check_suite, read_suite, suite_jobs

    if not Path(args.suite).is_file():
        return input_error(f"{args.suite}: no such suite file")
    try:  # every row checked before any run: a bad goal is bad input, not N failed runs
        suite = read_suite(args.suite)
        check_suite(suite, args.domain, seed=0)
    except tamp.TampError as err:
        print(err.render(), file=sys.stderr)
        return EXIT_INPUT
    jobs = suite_jobs(suite, planners, list(range(args.seeds)), args.time_limit, args.domain)
    rows = _sweep(args, jobs)
    if rows is None:
        return EXIT_INPUT
    _, paths = write_all(rows, args.out)
    print(family_table(summarize_families(rows)))
    errors = sorted({(r["planner"], r["error"]) for r in rows if r["error"]})
    for planner, message in errors:
        print(f"{planner}: {message}")
    print(f"{len(suite.rows)} instructions x {len(planners)} planners x {args.seeds} seeds; per instruction in {paths['md']}")
    print(f"wrote {paths['csv']}, {paths['families']}, {paths['md']}, {paths['png']}")
    return EXIT_OK


def _choices(text: str, allowed: list[str], flag: str, what: str) -> list[str] | None:
    """The comma-separated names of ``text``, or None after printing the first one not ``allowed``."""
    names = [v.strip() for v in text.split(",") if v.strip()]
    wrong = [v for v in names if v not in allowed]
    if wrong or not names:
        input_error(f"{flag}: unknown {what} {wrong[0] if wrong else '(none)'!r}; choose from {', '.join(allowed)}")
        return None
    return names


def _sweep(args, jobs: list) -> list[dict] | None:
    """Every job's row (streamed into ``--out``'s results.csv; ``--resume``: the rows there
    kept); None after printing why an existing results.csv cannot be resumed."""
    from tamp.compare.stream import Sweep
    from tamp.errors import TampError
    from tamp.progress import numbered_lines, shown, tick

    if args.execute:
        from tamp.compare.runner import SKILL_VARIANTS
        from tamp.execute.observe import readings as known_readings

        variants = _choices(args.skills, list(SKILL_VARIANTS), "--skills", "variant")
        readings = _choices(args.predicates, known_readings(), "--predicates", "reading")
        if variants is None or readings is None:
            return None
        jobs = [dataclasses.replace(job, execute=True, skills=v, predicates=r)
                for job in jobs for v in variants for r in readings]  # fmt: skip
    try:
        sweep = Sweep(jobs, args.out, resume=args.resume)
    except TampError as err:
        print(err.render(), file=sys.stderr)
        return None
    if args.resume:
        print(f"resuming: {len(jobs) - len(sweep.todo)} of {len(jobs)} runs already in {sweep.path}", file=sys.stderr)
    # on a terminal one line counts the runs and names the running ones; piped, a line per finished run
    progress = tick if sys.stderr.isatty() else numbered_lines(len(sweep.todo))
    try:
        with shown("compare runs", total=len(sweep.todo), delay=0.0):
            return sweep.run(workers=args.workers, backend=args.backend, address=args.address, retries=args.retries,
                             progress=progress)
    except KeyboardInterrupt:
        print(f"tamp: finished runs are in {sweep.path}: the same command with --resume runs the rest", file=sys.stderr)
        raise


def main(argv: list[str] | None = None) -> int:
    parser = Parser(prog="tamp compare", description="Compare planners on problems and seeds.")
    add_arguments(parser)
    try:
        return command(parser.parse_args(argv))
    except KeyboardInterrupt:  # as the tamp command: a line, not a traceback
        print("tamp: interrupted", file=sys.stderr)
        return 130


if __name__ == "__main__":
    sys.exit(main())
