"""``tamp execute DOMAIN PROBLEM [--planner P] [--seed S] [--faults SPEC] [--max-replans N]
[--max-retrials M] [--time-limit S] [--json OUT] [--render OUT.gif|OUT.png]``.

Runs the task closed-loop in PyBullet physics (Algorithm 1: observe, back up, retry,
replan) and prints one summary line on stderr. Exit 0 when the goal holds in the simulated
scene at the end, 1 when not (with a one-line reason), 2 on bad input (one line naming it).
"""

from __future__ import annotations

import argparse
import json
import sys
from pathlib import Path

from tamp.cli_parser import EXIT_FAIL, EXIT_OK, input_error


def register(subparsers) -> argparse.ArgumentParser:
    """Add ``execute`` to the ``tamp`` command's subparsers (sets ``func``)."""
    # The defaults are the executor's (MAX_REPLANS 3, MAX_RETRIALS 2, 300 s): importing it here
    # would load the geometry stack for every tamp command.
    p = subparsers.add_parser("execute", help="execute a task closed-loop in PyBullet physics "
                                             "(observe, back up, retry, replan)")  # fmt: skip
    p.add_argument("files", nargs="+", metavar="[DOMAIN] PROBLEM",
                   help="the problem file, after its domain file (default: the domain file beside the problem)")
    p.add_argument("--planner", default="bfs", help="planner name, as for tamp plan (default bfs)")
    p.add_argument("--seed", type=int, help="seeds the scene, planning, physics and faults")
    p.add_argument("--faults", metavar="SPEC",
                   help="e.g. displace=0.3,drop=0.2,slip=0.1,intruder=0.1,noise=0.005[,limit=N]")  # fmt: skip
    p.add_argument("--max-replans", type=int, metavar="N", help="plans after the first (default 3)")
    p.add_argument("--max-retrials", type=int, metavar="M", help="runs of a step after its first (default 2)")
    p.add_argument("--time-limit", type=float, metavar="S", help="wall s for the whole run (default 300)")
    p.add_argument("--predicates", default="geometric", metavar="READING",
                   help="how Observe() reads the state: geometric, the classifiers (default), or learned, the point-cloud "
                        "classifiers of DOMAIN_FOLDER/learned/predicates (disagreements go to the JSON)")
    p.add_argument("--json", metavar="OUT", help="write the execution result as JSON")
    p.add_argument("--render", metavar="OUT", help="draw the scene at the start and after every skill (.gif or .png)")
    p.set_defaults(func=command)
    return p


def command(args) -> int:
    from tamp.cli_files import positional_files
    from tamp.execute.faults import FaultSpec
    from tamp.lang.loader import load_domain, load_problem
    from tamp.planning import PLANNERS

    for name in ("max_replans", "max_retrials"):
        if getattr(args, name) is not None and getattr(args, name) < 0:
            return input_error(f"--{name.replace('_', '-')} must be >= 0")
    if args.time_limit is not None and args.time_limit <= 0:
        return input_error("--time-limit must be positive")
    spec = FaultSpec.parse(args.faults)  # a TampError: tamp.cli prints its one line, exit 2
    if args.planner not in PLANNERS:
        raise PLANNERS.unknown(args.planner)
    positional_files(args, ("problem",))
    domain = load_domain(Path(args.domain))
    problem = load_problem(Path(args.problem), domain, seed=args.seed)
    if problem.initial_scene is None:
        return input_error(f"{args.problem}: the problem has no :scene to execute in")
    if args.render and Path(args.render).suffix.lower() not in (".gif", ".png"):
        return input_error(f"cannot render to {args.render}: use a .gif or .png file name")
    from tamp.execute.observe import readings

    if args.predicates not in readings():
        return input_error(f"--predicates: unknown reading {args.predicates!r}; choose from {', '.join(readings())}")

    from tamp.execute.algorithm import execute
    from tamp.progress import shown

    limits = {"max_replans": args.max_replans, "max_retrials": args.max_retrials, "time_limit": args.time_limit}
    with shown(f"executing ({args.planner})"):
        given = {k: v for k, v in limits.items() if v is not None}
        film = bool(args.render) and Path(args.render).suffix.lower() == ".gif"  # the GIF shows the motion
        result = execute(problem, args.planner, seed=args.seed, faults=spec, predicates=args.predicates, film=film,
                         **given)  # fmt: skip
    if args.json:
        Path(args.json).write_text(json.dumps(result.to_dict(), indent=1) + "\n")
    if args.render:
        from tamp.sim.render import task_title

        print(f"; rendered {render(result, args.render, task_title(problem))}", file=sys.stderr)
    if not result.success:
        print(f"tamp: goal not reached: {result.status}: {result.reason}", file=sys.stderr)
        print(result.summary(), file=sys.stderr)
        return EXIT_FAIL
    sys.stdout.write("".join(f"{e.step}\n" for e in result.trace if e.event == "skill"))  # what the robot did
    print(result.summary(), file=sys.stderr)
    return EXIT_OK


def render(result, out: str, title: str = "") -> Path:
    """An execution as a GIF (its film at 10 frames a second: :func:`~tamp.execute.film.film_shots`)
    or a PNG grid of its key frames (the observed scene at the start and after every skill);
    PyBullet's offscreen renderer."""
    from tamp.execute.film import FPS, film_shots
    from tamp.sim.render import save_frames, scene_shot, shot_frames

    path = Path(out)
    if path.suffix.lower() == ".gif" and result.film:
        return save_frames(shot_frames(result.key_frames[0].scene, film_shots(result), title), path, fps=FPS)
    shots = [scene_shot(k.scene, k.fingers, f"{k.caption}  (t = {k.sim_time:.1f} s)") for k in result.key_frames]
    return save_frames(shot_frames(result.key_frames[0].scene, shots, title), path, fps=1.5)
