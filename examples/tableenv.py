"""Text2Motion's TableEnv: plan every task with geometric verification, print and render the plans.

Run from the repository root:  python examples/tableenv.py [--seed N] [--render DIR]
The hook tasks show the point of verification: the direct plan (pick the box) fails
geometrically, and the planner finds the plan with the hook instead.
"""

from __future__ import annotations

import argparse
import time
from pathlib import Path

import tamp

TABLEENV = Path(__file__).resolve().parents[1] / "domains" / "tableenv"


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--seed", type=int, default=0)
    parser.add_argument("--render", type=Path, metavar="DIR", help="write one PNG of key frames per task")
    args = parser.parse_args()
    start = time.perf_counter()
    domain = tamp.load_domain(TABLEENV / "domain.pddl")
    paths = sorted((TABLEENV / "problems").glob("*.pddl"))
    solved = 0
    for path in paths:
        problem = tamp.load_problem(path, domain, seed=args.seed)
        plan = tamp.plan(problem, "bfs", seed=args.seed, time_limit=30)
        geometry = plan.stats.get("geometry", {})
        print(f"== {problem.name}: {problem.instruction}")
        if not plan.solved:
            print(f"   no plan: {plan.reason}")
            continue
        solved += 1
        print(f"   verified in {geometry['seconds']:.2f} s after {geometry['candidates_verified']} candidate plan(s):")
        for number, step in enumerate(plan, 1):
            print(f"   {number}. {step}")
        if args.render:
            from tamp.sim.render import render

            args.render.mkdir(parents=True, exist_ok=True)
            print(f"   rendered {render(problem.initial_scene, plan.geometry, args.render / f'{problem.name}.png')}")
    print(f"== solved {solved}/{len(paths)} tasks in {time.perf_counter() - start:.1f} s (seed {args.seed})")


if __name__ == "__main__":
    main()
