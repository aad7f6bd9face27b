"""Stack 3 to 6 cubes into towers with the Panda: the shortest plan that passes geometric verification.

Run from the repository root:  python examples/blocks_panda.py [--seed N] [--render OUT.gif]
"""

from __future__ import annotations

import argparse
from pathlib import Path

import tamp

BLOCKS = Path(__file__).resolve().parents[1] / "domains" / "blocks"


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--seed", type=int, default=0)
    parser.add_argument("--render", type=Path, metavar="OUT", help="a .png or .gif of the six-block tower")
    args = parser.parse_args()
    domain = tamp.load_domain(BLOCKS / "domain.pddl")
    for n in range(3, 7):
        problem = tamp.load_problem(BLOCKS / "problems" / f"tower{n}.pddl", domain, seed=args.seed)
        plan = tamp.plan(problem, "bfs", seed=args.seed)
        motions = sum(len(s["segments"]) for s in plan.geometry["steps"]) if plan.solved else 0
        print(f"tower{n}: {plan.status}, {len(plan)} skills, {motions} motion segments, "
              f"{plan.stats['geometry']['seconds']:.2f} s: {' '.join(map(str, plan))}")  # fmt: skip
        if args.render and n == 6 and plan.solved:
            from tamp.sim.render import render

            print(f"rendered {render(problem.initial_scene, plan.geometry, args.render)}")


if __name__ == "__main__":
    main()
