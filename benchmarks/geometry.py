"""The geometry benchmark in one run: collision checking, motion planning, whole tasks.

1. ``geometry_collision``: checks/s of tamp's FCL checker (batched and single) against a
   PyBullet ``getClosestPoints`` checker over the same link pairs, and their agreement.
2. ``geometry_motion``: 100 pre-grasp queries, tamp's ``plan_motion`` against a
   pybullet-planning-style BiRRT on the PyBullet checker: success, medians, path length.
3. ``geometry_tasks``: every TableEnv and blocks task on 10 seeds, 30 s each.

    python benchmarks/geometry.py            # all three, about five minutes
    python benchmarks/geometry.py --quick    # fewer configurations, queries and seeds
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent))

import geometry_collision  # noqa: E402
import geometry_motion  # noqa: E402
import geometry_tasks  # noqa: E402


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--quick", action="store_true")
    args = parser.parse_args(argv)
    status = 0
    print("== 1. collision checking")
    status |= geometry_collision.main(["--n", "300", "--repeat", "1"] if args.quick else [])
    print("\n== 2. motion planning")
    status |= geometry_motion.main(["--queries", "20"] if args.quick else [])
    print("\n== 3. tasks")
    status |= geometry_tasks.main(["--seeds", "2"] if args.quick else [])
    return status


if __name__ == "__main__":
    sys.exit(main())
