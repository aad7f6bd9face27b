"""The ``tamp`` command: check, plan and validate.

Exit codes: 0 success; 1 no plan / invalid plan; 2 bad input. Errors are one
``FILE:LINE:COL: error: MESSAGE`` line plus the source line and a caret, never a traceback.
"""

from __future__ import annotations

import argparse
import re
import sys
from pathlib import Path

from tamp.errors import TampError
from tamp.lang.loader import load_domain, load_problem, read_source
from tamp.model import Domain
from tamp.plan import Plan, parse_plan
from tamp.planning import PLANNERS, plan, planner_spec
from tamp.search.heuristics import HEURISTICS
from tamp.validate import validate

from tamp.cli_files import PROBLEM_DOMAIN, domain_file, positional_files
from tamp.cli_parser import EXIT_FAIL, EXIT_INPUT, EXIT_OK, Parser
from tamp.progress import shown


class _PlannersHelp(argparse.HelpFormatter):
    """Fills ``{planners}`` in help texts only when help is shown: finding plugin planners
    reads every installed package's metadata (~25 ms), which a plain ``tamp plan`` should
    not pay."""

    def _expand_help(self, action) -> str:
        text = super()._expand_help(action)
        return text.replace("{planners}", ", ".join(PLANNERS.names())) if "{planners}" in text else text


EXIT_CODES = "exit codes: 0 solved (or valid); 1 no plan (or an invalid plan); 2 bad input, with a one-line error"


def _build_parser() -> argparse.ArgumentParser:
    parser = Parser(prog="tamp", description="Symbolic-geometric task and motion planning.", epilog=EXIT_CODES)
    from tamp.version import __version__

    parser.add_argument("--version", action="version", version=f"tamp {__version__}")
    sub = parser.add_subparsers(dest="command", required=True, parser_class=Parser)

    check = sub.add_parser("check", help="parse and check domain and problem files")
    check.add_argument("files", nargs="+", metavar="FILE")

    p = sub.add_parser("plan", help="plan for a problem", formatter_class=_PlannersHelp, epilog=EXIT_CODES)
    p.add_argument("files", nargs="+", metavar="[DOMAIN] PROBLEM",
                   help="the problem file, after its domain file (default: the domain file beside the problem)")
    p.add_argument("--planner", default="bfs",
                   help="planner name: {planners} (default bfs); options as NAME:KEY=VALUE, e.g. gbfs:heuristic=hff")
    p.add_argument("--heuristic", choices=HEURISTICS.names(), help="heuristic for gbfs/astar (default: the planner's)")
    p.add_argument("--time-limit", type=float, metavar="SECONDS",
                   help="seconds for the whole call: grounding, search, geometry, LLM (default: the planner's own; "
                        "LLM planners 120)")
    p.add_argument("--node-limit", type=int, metavar="N", help="search nodes to expand at most (default: no limit)")
    p.add_argument("--seed", type=int, help="samples the scene and seeds the planner (default: the scene's own seed)")
    p.add_argument("--out", metavar="PLANFILE", help="also write the plan to this file")
    p.add_argument("--json", metavar="JSONFILE", help="write the result as JSON (with replay data for scenes)")
    p.add_argument("--render", metavar="OUT", help="draw key frames of a geometric plan (.png or .gif)")

    v = sub.add_parser("validate", help="validate a plan file: symbolically, and its geometry when the problem has "
                                        "a scene", epilog=EXIT_CODES)  # fmt: skip
    v.add_argument("files", nargs="+", metavar="[DOMAIN] PROBLEM PLANFILE",
                   help="the plan file, after its problem and that problem's domain (default: the domain file beside "
                        "the problem)")
    v.add_argument("--symbolic", action="store_true", help="check only the symbolic plan, not its geometry (default: "
                                                           "both, for a problem with a scene)")  # fmt: skip
    v.add_argument("--seed", type=int, help="samples the scene and seeds the geometric sampling (default: the scene's "
                                            "own seed)")  # fmt: skip
    v.add_argument("--time-limit", type=float, default=60.0, metavar="SECONDS",
                   help="seconds for geometric verification (default 60)")

    # Learned feasibility and planner comparison load torch / matplotlib only when they run.
    from tamp.compare.cli import register as register_compare
    from tamp.execute.cli import register as register_execute
    from tamp.learned.feasibility.cli import register as register_learn
    from tamp.learned.predicates.cli import register as register_learnpred
    from tamp.learned.skills.cli import register as register_learnskills
    from tamp.llm.train.cli import register as register_train_llm

    register_learn(sub)
    register_learnskills(sub)
    register_learnpred(sub)
    register_train_llm(sub)
    register_compare(sub)
    register_execute(sub)
    return parser


def main(argv: list[str] | None = None) -> int:
    try:  # the parser lists registered names: TAMP_PLUGINS is imported while it is built
        parser = _build_parser()
    except TampError as err:
        print(err.render(), file=sys.stderr)
        return EXIT_INPUT
    args = parser.parse_args(argv)
    try:
        if hasattr(args, "func"):  # subcommands registered by tamp.learned.feasibility and tamp.compare
            return args.func(args)
        return {"check": _check, "plan": _plan, "validate": _validate}[args.command](args)
    except TampError as err:
        print(err.render(), file=sys.stderr)
        return EXIT_INPUT
    except KeyboardInterrupt:
        print("tamp: interrupted", file=sys.stderr)
        return 130


# ---------------------------------------------------------------------- commands

_DOMAIN_HEAD = re.compile(r"\(\s*define\s*\(\s*domain\b", re.IGNORECASE)


def _check(args) -> int:
    texts = {}
    for name in args.files:
        texts[name] = read_source(Path(name))[0]
    domains: dict[str, Domain] = {}
    failures = 0
    for name, text in texts.items():
        if _DOMAIN_HEAD.search(text):
            try:
                domain = load_domain(Path(name))
                domains[domain.name] = domain
                print(f"{name}: ok (domain {domain.name}: {len(domain.predicates)} predicates, {len(domain.skills)} skills)")
            except TampError as err:
                print(err.render(), file=sys.stderr)
                failures += 1
    for name, text in texts.items():
        if _DOMAIN_HEAD.search(text):
            continue
        try:
            domain = _domain_for(name, text, domains)
            problem = load_problem(Path(name), domain)
            print(f"{name}: ok (problem {problem.name}: {len(problem.objects)} objects, {len(problem.init)} facts)")
        except TampError as err:
            print(err.render(), file=sys.stderr)
            failures += 1
    return EXIT_OK if failures == 0 else EXIT_INPUT


def _domain_for(name: str, text: str, domains: dict[str, Domain]) -> Domain:
    """The domain a problem names: among the files given, else a domain*.pddl beside it."""
    match = PROBLEM_DOMAIN.search(text)
    wanted = match.group(1).lower() if match else None
    if wanted in domains:
        return domains[wanted]
    _, domain = domain_file(name, wanted)
    domains[domain.name] = domain
    return domain


def _plan(args) -> int:
    name, spec_options = planner_spec(args.planner)  # "NAME:KEY=VALUE...": a planner with options
    if name not in PLANNERS:  # before loading files: a typo is the first thing to report
        raise PLANNERS.unknown(name)
    positional_files(args, ("problem",))
    if args.render and Path(args.render).suffix.lower() not in (".png", ".gif"):
        raise TampError(f"cannot render to {args.render}: use a .png or .gif file name")
    domain = load_domain(Path(args.domain))
    problem = load_problem(Path(args.problem), domain, seed=args.seed)  # the planners default to this seed
    if args.render and problem.scene is None:  # before planning: the run could not be drawn
        raise TampError("--render needs a problem with a :scene", file=args.problem)
    options = {"time_limit": args.time_limit, "node_limit": args.node_limit, **spec_options}
    if args.heuristic:
        options["heuristic"] = args.heuristic
    with shown(f"planning ({args.planner})"):  # a line on a terminal's stderr only for long runs
        result = plan(problem, name, **{k: v for k, v in options.items() if v is not None})
    if args.json:
        from tamp.plan_json import write_plan_json

        write_plan_json(args.json, result, problem, seed=args.seed, domain_file=args.domain, problem_file=args.problem,
                        planner_options={k: v for k, v in options.items() if v is not None})  # fmt: skip
    summary = _summary(result)
    llm = result.stats.llm
    if llm is not None and llm.adapter_kind == "none" and llm.prompt == "zero-shot":
        print(f"tamp: note: {domain.name} has neither a trained adapter nor few-shot examples, so the base model "
              f"plans zero-shot; train one with: tamp train-llm {Path(args.domain).parent}", file=sys.stderr)  # fmt: skip
    if not result.solved:
        print(f"tamp: no plan: {result.reason}", file=sys.stderr)
        print(summary, file=sys.stderr)
        return EXIT_FAIL
    sys.stdout.write(result.to_ipc())
    print(f"{summary}, length {len(result)}", file=sys.stderr)
    if args.out:
        Path(args.out).write_text(result.to_ipc())
    if args.render:
        if result.geometry is None:
            raise TampError("--render needs a problem with a :scene", file=args.problem)
        from tamp.sim.render import render, task_title  # PyBullet only when drawing

        out = render(problem.initial_scene, result.geometry, args.render, task_title(problem))
        print(f"; rendered {out}", file=sys.stderr)
    return EXIT_OK


def _summary(result: Plan) -> str:
    """``; planner P: STATUS, <work>, search S s, geometry G s, LLM L s`` (the parts that ran);
    the work in words: ``16 nodes expanded, 1 candidate plan verified``."""
    stats = result.stats
    llm, search, geometry = stats.llm, stats.search, stats.geometry
    times: list[tuple[str, float]] = []
    if llm is not None:  # an LLM planner: its calls, tokens and rejections instead of search nodes
        model = llm.model or llm.backend or "?"
        if llm.adapter_kind == "general":
            model += " + the general adapter"
        elif llm.adapter:
            model += f" + adapter {Path(llm.adapter).parent.parent.name}/{Path(llm.adapter).name}"
        if llm.prompt and llm.prompt != "zero-shot":
            model += f", {llm.prompt.split(' (')[0]}"
        work = f"{model}, {_count(llm.calls, 'LLM call')}, {_count(llm.tokens, 'token')}, " \
               f"{_count(llm.rejected, 'rejected proposal')}"
        times.append(("LLM", llm.seconds))
    else:
        work = f"{_count(search.expanded if search is not None else 0, 'node')} expanded"
        times.append(("search", search.seconds if search is not None else 0.0))
    if geometry is not None:
        times.append(("geometry", geometry.seconds))
        work += f", {_count(geometry.candidates_verified, 'candidate plan')} verified"
    if llm is not None:
        times.append(("total", llm.seconds_total))
    shown_times = ", ".join(f"{name} {seconds:.3f} s" for name, seconds in times)
    return f"; planner {result.planner}: {result.status}, {work}, {shown_times}"


def _count(n: int, noun: str) -> str:
    """``1 node``, ``4 nodes``."""
    return f"{n} {noun}{'' if n == 1 else 's'}"


def _validate(args) -> int:
    positional_files(args, ("problem", "plan"))
    domain = load_domain(Path(args.domain))
    problem = load_problem(Path(args.problem), domain)
    text, file = read_source(Path(args.plan))
    steps = parse_plan(text, file)
    result = validate(problem, steps)
    if not result.valid:
        print(f"plan invalid: {result.message()}")
        return EXIT_FAIL
    if args.symbolic or problem.initial_scene is None:
        where = "; geometry not checked (--symbolic)" if problem.initial_scene is not None else " (no scene)"
        print(f"plan valid: {_count(len(steps), 'step')} reach the goal{where}")
        return EXIT_OK
    from tamp.verify.planner import verify_steps  # geometry loads only when a scene needs it

    plan, judgement = verify_steps(problem, steps, seed=problem.planning_seed(args.seed), time_limit=args.time_limit)
    geometry = plan.stats.geometry
    if not judgement.success:
        print(f"plan invalid: {_count(len(steps), 'step')} reach the goal symbolically, but {judgement.reason}")
        return EXIT_FAIL
    print(f"plan valid: {_count(len(steps), 'step')} reach the goal, and their geometry verifies "
          f"({_count(geometry.samples, 'sample')}, {_count(geometry.motion_plans, 'motion plan')}, "
          f"{geometry.seconds:.2f} s)")  # fmt: skip
    return EXIT_OK


def entry_point() -> None:
    import os

    # before torch starts OpenMP: idle threads must not spin while another process computes
    os.environ.setdefault("OMP_WAIT_POLICY", "PASSIVE")
    sys.exit(main())


if __name__ == "__main__":
    entry_point()
