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
        result = execute(problem, args.planner, seed=args.seed, faults=spec, predicates=args.predicates, **given)
    if args.json:
        Path(args.json).write_text(json.dumps(result.to_dict(), indent=1) + "\n")
    if args.render:
        print(f"; rendered {render(result, args.render)}", file=sys.stderr)
    if not result.success:
        print(f"tamp: goal not reached: {result.status}: {result.reason}", file=sys.stderr)
        print(result.summary(), file=sys.stderr)
        return EXIT_FAIL
    sys.stdout.write("".join(f"{e.step}\n" for e in result.trace if e.event == "skill"))  # what the robot did
    print(result.summary(), file=sys.stderr)
    return EXIT_OK


def render(result, out: str) -> Path:
    """Key frames of an execution (the observed scene at the start and after every skill),
    captioned, as a GIF or a PNG grid; PyBullet's offscreen renderer, as ``tamp plan --render``."""
    import numpy as np
    from PIL import Image

    from tamp.sim.render import CAPTION, HEIGHT, WIDTH, captioned, fit_camera, snapshot, world_bounds
    from tamp.sim.world import PyBulletWorld

    first = result.key_frames[0].scene
    base = np.asarray(first.robot.base.position, dtype=float)
    images = []
    with PyBulletWorld(first) as world:
        lo, hi = world_bounds(world, base)
        for frame in result.key_frames:
            world.set_scene(frame.scene)
            f_lo, f_hi = world_bounds(world, base)
            lo, hi = np.minimum(lo, f_lo), np.maximum(hi, f_hi)
        camera = fit_camera(lo, hi)
        for frame in result.key_frames:
            world.set_scene(frame.scene)
            images.append(captioned(snapshot(world, camera), f"{frame.caption}  (t = {frame.sim_time:.1f} s)"))
    path = Path(out)
    if path.suffix.lower() == ".gif":
        images[0].save(path, save_all=True, append_images=images[1:], duration=700, loop=0)
        return path
    columns = min(4, len(images))
    sheet = Image.new("RGB", (columns * WIDTH, -(-len(images) // columns) * (HEIGHT + CAPTION)), "white")
    for i, image in enumerate(images):
        sheet.paste(image, ((i % columns) * WIDTH, (i // columns) * (HEIGHT + CAPTION)))
    sheet.save(path)
    return path
