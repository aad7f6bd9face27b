"""Plan block stacking with every symbolic planner, validate, and enumerate alternatives.

Run from the repository root:  python examples/plan_blocks.py
"""

from __future__ import annotations

import itertools
from pathlib import Path

import tamp

HERE = Path(__file__).resolve().parent
BLOCKS = HERE.parent / "domains" / "blocks"


def main() -> None:
    domain = tamp.load_domain(BLOCKS / "domain.pddl")
    for path in sorted((BLOCKS / "problems").glob("*.pddl")):
        problem = tamp.load_problem(path, domain)
        print(f"== {problem.name}: {problem.instruction}")
        for planner in ("bfs", "gbfs", "astar"):
            plan = tamp.plan(problem, planner, seed=0)
            check = tamp.validate(problem, plan)
            stats = plan.stats
            print(
                f"  {planner:5s} {plan.status}: {len(plan)} skills, {stats['expanded']} expanded, "
                f"{stats['seconds'] * 1000:.1f} ms, {'valid' if check.valid else 'INVALID: ' + check.message()}"
            )
        best = tamp.plan(problem, "bfs")
        for number, step in enumerate(best, 1):
            print(f"    {number:2d}. {str(step):24s} {domain.skill(step.skill).describe(step.args)}")
        alternatives = list(itertools.islice(tamp.enumerate_plans(problem, max_length=len(best) + 2), 5))
        print(f"  first {len(alternatives)} plans by length: {[len(p) for p in alternatives]}")


if __name__ == "__main__":
    main()
