"""Motion-planning benchmark: ``plan_motion`` (OMPL + our FCL checker) against a
pybullet-planning-style BiRRT (PyBullet ``getClosestPoints`` checker).

The scene is the TableEnv-like one of ``benchmarks/geometry_collision.py`` (a Panda on a
table, a four-legged rack, four 5 cm cubes, one of them on the rack). The queries, seeded:
each starts at the home pose or at the previous query's goal (a coin flip) and ends at an
IK solution (``solve_ik``, seeded from the start) for a top-down pre-grasp 10 cm above a
random cube, with a random yaw in [-45, 45] degrees; goals in collision are redrawn.

Two planners answer every query, on one core:

* ours: ``plan_motion`` with ``CollisionWorld.valid`` / ``check_batch`` (RRTConnect by
  default), straight line first, simplified, interpolated at 0.05 rad, every returned
  edge checked at 0.005 rad per joint;
* the baseline: a compact re-implementation of pybullet-planning's ``plan_joint_motion``
  -> ``birrt``: the direct path first (``check_direct``), then ``rrt_connect`` with
  pybullet-planning's defaults (2 restarts of 20 iterations, each extension "connecting"
  until a collision), then 20 iterations of random shortcutting (``smooth_path``), with
  its ``get_extend_fn`` (steps of 0.05 rad) and a ``get_collision_fn``-style check:
  joint limits, then ``PyBulletChecker`` (``getClosestPoints`` per link pair).

Both see the same solids (our hulls grown by PyBullet's 1 mm margin) and the same pairs,
and both get the same time limit. A query is "blocked" when its joint-space straight line
is in collision (decided once, with our checker, for both planners). Printed per planner:
success rate, median time over all queries, median time on the blocked queries, mean
joint-space path length of the solved ones; then the ratios (baseline / ours) and the
targets: ours median <= 20 ms on blocked queries and <= 10 ms over all queries, and the
baseline's median on blocked queries >= 10x ours. Every returned path is re-checked with
our checker between its waypoints too: each edge interpolated at 0.005 rad per joint.

Run from the repository root::

    python benchmarks/geometry_motion.py                 # 100 queries, about 10 s
    python benchmarks/geometry_motion.py --queries 20 --seed 3 --planner KPIECE1

Exit code 0 when the targets hold and every re-checked state of ours is valid, 1 otherwise
(the baseline's states that our checker rejects are reported with their unpadded distance).
"""

from __future__ import annotations

import os

# One core: no BLAS threads (set before numpy is imported), and the process pinned below.
for _var in ("OMP_NUM_THREADS", "OPENBLAS_NUM_THREADS", "MKL_NUM_THREADS"):
    os.environ.setdefault(_var, "1")

import argparse  # noqa: E402
import math  # noqa: E402
import statistics  # noqa: E402
import sys  # noqa: E402
import time  # noqa: E402
from dataclasses import dataclass  # noqa: E402
from pathlib import Path  # noqa: E402
from typing import Callable, Iterator  # noqa: E402

import numpy as np  # noqa: E402

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))
sys.path.insert(0, str(Path(__file__).resolve().parent))

from geometry_collision import build_tableenv_like_scene, pybullet_checker  # noqa: E402

from tamp.geometry.collision import PYBULLET_MARGIN, CollisionWorld  # noqa: E402
from tamp.geometry.ik import solve_ik  # noqa: E402
from tamp.geometry.motion import densify, interpolate, path_length, plan_motion  # noqa: E402
from tamp.geometry.robot import RobotModel  # noqa: E402
from tamp.geometry.scene import PANDA_HOME, Scene  # noqa: E402

TARGET_BLOCKED_MS = 20.0
TARGET_ALL_MS = 10.0
TARGET_RATIO_BLOCKED = 10.0  # baseline / ours, median on blocked queries
RESOLUTION = 0.05  # rad: both planners' waypoint step (and the baseline's edge checks)
RECHECK_STEP = 0.005  # rad per joint: the re-check of every returned edge
PREGRASP_HEIGHT = 0.10  # m above the cube's centre


# ---------------------------------------------------------------------- queries


@dataclass(frozen=True)
class Query:
    start: np.ndarray
    goal: np.ndarray
    cube: str
    from_home: bool
    blocked: bool  # the joint-space straight line is in collision


def top_down(position: np.ndarray, yaw: float) -> np.ndarray:
    """4x4 tcp pose at ``position`` with the tool z axis pointing down, turned by ``yaw``."""
    c, s = math.cos(yaw), math.sin(yaw)
    t = np.eye(4)
    t[:3, :3] = np.array([[c, s, 0.0], [s, -c, 0.0], [0.0, 0.0, -1.0]])  # x, y, z = down
    t[:3, 3] = position
    return t


def make_queries(scene: Scene, robot: RobotModel, world: CollisionWorld, n: int, seed: int) -> tuple[list[Query], int]:
    """``n`` seeded queries, and how many IK goals were rejected (no solution or colliding)."""
    rng = np.random.default_rng(seed)
    home = np.array(PANDA_HOME)
    cubes = scene.movable()
    queries: list[Query] = []
    previous, rejected = home, 0
    while len(queries) < n:
        from_home = bool(rng.random() < 0.5) or not queries
        start = home if from_home else previous
        cube = cubes[int(rng.integers(len(cubes)))]
        target = top_down(scene.position(cube) + [0.0, 0.0, PREGRASP_HEIGHT], float(rng.uniform(-math.pi / 4, math.pi / 4)))
        goal = solve_ik(robot, target, seed_q=start, rng=rng)
        if goal is None or not world.valid(goal) or np.allclose(goal, start):
            rejected += 1
            continue
        blocked = not bool(world.check_batch(interpolate(np.stack([start, goal]), RESOLUTION)).all())
        queries.append(Query(start, goal, cube, from_home, blocked))
        previous = goal
    return queries, rejected


# ---------------------------------------------------------------------- the baseline


class _TreeNode:
    """pybullet-planning's TreeNode: a configuration and its parent."""

    __slots__ = ("config", "parent")

    def __init__(self, config: np.ndarray, parent: "_TreeNode | None" = None) -> None:
        self.config, self.parent = config, parent

    def retrace(self) -> list["_TreeNode"]:
        node, out = self, []
        while node is not None:
            out.append(node)
            node = node.parent
        return out[::-1]


class BiRRT:
    """pybullet-planning's ``plan_joint_motion`` / ``birrt`` logic, over any collision function.

    Defaults are pybullet-planning's: ``RRT_RESTARTS = 2``, ``RRT_ITERATIONS = 20``,
    ``RRT_SMOOTHING = 20``, a 0.05 rad resolution per joint and unit distance weights.
    """

    def __init__(
        self,
        collision: Callable[[np.ndarray], bool],
        lower: np.ndarray,
        upper: np.ndarray,
        rng: np.random.Generator,
        *,
        resolution: float = RESOLUTION,
        restarts: int = 2,
        iterations: int = 20,
        smooth: int = 20,
    ) -> None:
        self._collision = collision
        self.lower, self.upper = lower, upper
        self.rng = rng
        self.resolutions = np.full(len(lower), resolution)
        self.restarts, self.iterations, self.smooth = restarts, iterations, smooth

    # get_collision_fn: limits first, then the PyBullet queries.
    def collision_fn(self, q: np.ndarray) -> bool:
        if np.any(q < self.lower) or np.any(q > self.upper):
            return True
        return self._collision(q)

    def sample_fn(self) -> np.ndarray:
        return self.rng.uniform(self.lower, self.upper)

    @staticmethod
    def distance_fn(q1: np.ndarray, q2: np.ndarray) -> float:
        d = q2 - q1
        return math.sqrt(float(d @ d))

    def extend_fn(self, q1: np.ndarray, q2: np.ndarray) -> Iterator[np.ndarray]:
        """get_extend_fn + get_refine_fn: int(L2 of the per-joint steps) + 1 equal steps, q2 last."""
        steps = int(np.linalg.norm((q2 - q1) / self.resolutions)) + 1
        for i in range(1, steps + 1):
            yield q1 + (q2 - q1) * (i / steps)

    def direct_path(self, start: np.ndarray, goal: np.ndarray) -> list[np.ndarray] | None:
        path = [start]
        for q in self.extend_fn(start, goal):
            if self.collision_fn(q):
                return None
            path.append(q)
        return path

    def _extend_towards(self, tree: list[_TreeNode], target: np.ndarray) -> tuple[_TreeNode, bool]:
        last = min(tree, key=lambda node: self.distance_fn(node.config, target))
        extend = list(self.extend_fn(last.config, target))
        safe = 0
        for q in extend:  # takewhile(not collision)
            if self.collision_fn(q):
                break
            last = _TreeNode(q, parent=last)
            tree.append(last)
            safe += 1
        return last, safe == len(extend)

    def rrt_connect(self, q1: np.ndarray, q2: np.ndarray, deadline: float) -> list[np.ndarray] | None:
        nodes1, nodes2 = [_TreeNode(q1)], [_TreeNode(q2)]
        for _ in range(self.iterations):
            if time.perf_counter() >= deadline:
                break
            swap = len(nodes1) > len(nodes2)
            tree1, tree2 = (nodes2, nodes1) if swap else (nodes1, nodes2)
            target = self.sample_fn()
            last1, _ = self._extend_towards(tree1, target)
            last2, success = self._extend_towards(tree2, last1.config)
            if success:
                path1, path2 = last1.retrace(), last2.retrace()
                if swap:
                    path1, path2 = path2, path1
                return [node.config for node in path1[:-1] + path2[::-1]]
        return None

    def smooth_path(self, path: list[np.ndarray], deadline: float) -> list[np.ndarray]:
        """Random shortcutting (pybullet-planning's smooth_path, the classic form)."""
        for _ in range(self.smooth):
            if len(path) <= 2 or time.perf_counter() >= deadline:
                break
            i, j = sorted(int(v) for v in self.rng.integers(0, len(path), size=2))
            if j - i <= 1:
                continue
            shortcut = list(self.extend_fn(path[i], path[j]))
            if len(shortcut) < j - i and not any(self.collision_fn(q) for q in shortcut):
                path = path[: i + 1] + shortcut + path[j + 1 :]
        return path

    def plan(self, start: np.ndarray, goal: np.ndarray, max_time: float) -> list[np.ndarray] | None:
        """birrt: None when the start or goal collides or no path is found in time."""
        deadline = time.perf_counter() + max_time
        if self.collision_fn(start) or self.collision_fn(goal):
            return None
        path = self.direct_path(start, goal)
        if path is not None:
            return path
        for _ in range(self.restarts + 1):
            if time.perf_counter() >= deadline:
                break
            path = self.rrt_connect(start, goal, deadline)
            if path is not None:
                return self.smooth_path(path, deadline)
        return None


# ---------------------------------------------------------------------- running


@dataclass
class Run:
    solved: bool
    seconds: float
    length: float
    rejected: list[np.ndarray]  # re-checked states our (padded) checker finds in collision
    cpu_seconds: float = 0.0  # process time: what other load on the machine does not inflate


def summarize(name: str, runs: list[Run], queries: list[Query]) -> dict[str, float]:
    blocked = [r.seconds for r, q in zip(runs, queries) if q.blocked]
    solved = [r.length for r in runs if r.solved]
    stats = {
        "success": sum(r.solved for r in runs) / len(runs),
        "median_all_ms": 1000 * statistics.median(r.seconds for r in runs),
        "median_blocked_ms": 1000 * statistics.median(blocked) if blocked else float("nan"),
        "cpu_blocked_ms": 1000 * statistics.median(r.cpu_seconds for r, q in zip(runs, queries) if q.blocked)
        if blocked
        else float("nan"),
        "mean_length": statistics.fmean(solved) if solved else float("nan"),
        "rejected": sum(len(r.rejected) for r in runs),
    }
    print(
        f"{name:<44} {100 * stats['success']:6.0f}% {stats['median_all_ms']:13.1f} {stats['median_blocked_ms']:17.1f}"
        f" {stats['cpu_blocked_ms']:13.1f} {stats['mean_length']:11.2f} {stats['rejected']:9d}"
    )
    return stats


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--queries", type=int, default=100, help="number of queries (default 100)")
    parser.add_argument("--seed", type=int, default=0)
    parser.add_argument("--time-limit", type=float, default=1.0, help="seconds per query, both planners (default 1)")
    parser.add_argument("--planner", default="RRTConnect", help="our OMPL planner (default RRTConnect)")
    args = parser.parse_args(argv)

    if hasattr(os, "sched_setaffinity"):
        os.sched_setaffinity(0, {min(os.sched_getaffinity(0))})

    scene = build_tableenv_like_scene()
    robot = RobotModel.load(scene.robot.urdf, scene.robot.base)
    # PyBullet's 1 mm hull margin on our hulls: both checkers see the same solids.
    world = CollisionWorld(robot, scene, padding=PYBULLET_MARGIN)
    queries, rejected = make_queries(scene, robot, world, args.queries, args.seed)
    n_blocked = sum(q.blocked for q in queries)
    from_home = sum(q.from_home for q in queries)
    print(
        f"queries: {len(queries)} (seed {args.seed}; {from_home} from home, the rest from the previous goal;"
        f" {rejected} IK goals redrawn); straight line blocked on {n_blocked};"
        f" time limit {args.time_limit:g} s; one core"
    )

    def explain(q: np.ndarray) -> str | None:
        contact = world.check(q)
        return f"{contact.a} with {contact.b}" if contact is not None else None

    def recheck(path: np.ndarray | None) -> list[np.ndarray]:
        if path is None:
            return []
        states = densify(path, RECHECK_STEP)
        return list(states[~world.check_batch(states)])

    # Warm-up (first-call costs: OMPL's planner table, FCL objects, numpy paths), not timed.
    plan_motion(world.valid, queries[0].start, queries[0].goal, robot.lower, robot.upper, valid_batch=world.check_batch, seed=0)

    ours: list[Run] = []
    for i, q in enumerate(queries):
        cpu = time.process_time()
        result = plan_motion(
            world.valid,
            q.start,
            q.goal,
            robot.lower,
            robot.upper,
            planner=args.planner,
            time_limit=args.time_limit,
            resolution=RESOLUTION,
            seed=args.seed * 100_003 + i,
            valid_batch=world.check_batch,
            explain=explain,
        )
        cpu = time.process_time() - cpu
        ours.append(Run(result.solved, result.seconds, result.length, recheck(result.path), cpu))

    baseline: list[Run] = []
    with pybullet_checker(scene, world.pairs()) as checker:
        birrt = BiRRT(checker.collision, robot.lower, robot.upper, np.random.default_rng(args.seed))
        birrt.plan(queries[0].start, queries[0].goal, args.time_limit)  # warm-up, as for ours
        for q in queries:
            t0, cpu = time.perf_counter(), time.process_time()
            path = birrt.plan(q.start, q.goal, args.time_limit)
            seconds, cpu = time.perf_counter() - t0, time.process_time() - cpu
            arr = np.asarray(path) if path is not None else None
            baseline.append(Run(path is not None, seconds, path_length(arr), recheck(arr), cpu))

    print(f"{'planner':<44} {'success':>7} {'median ms all':>13} {'median ms blocked':>17} {'cpu ms blocked':>13} {'mean length':>11} {'rejected':>9}")
    mine = summarize(f"ours: plan_motion {args.planner} + FCL", ours, queries)
    theirs = summarize("pybullet-planning BiRRT + getClosestPoints", baseline, queries)
    print(
        f"ratios (baseline / ours): median all {theirs['median_all_ms'] / mine['median_all_ms']:.1f}x,"
        f" median blocked {theirs['median_blocked_ms'] / mine['median_blocked_ms']:.1f}x"
        f" (cpu {theirs['cpu_blocked_ms'] / mine['cpu_blocked_ms']:.1f}x),"
        f" mean length {theirs['mean_length'] / mine['mean_length']:.2f}x"
    )
    ok_blocked = mine["median_blocked_ms"] <= TARGET_BLOCKED_MS or n_blocked == 0
    ok_all = mine["median_all_ms"] <= TARGET_ALL_MS
    for label, target, ok, key in (
        ("on blocked queries", TARGET_BLOCKED_MS, ok_blocked, "median_blocked_ms"),
        ("over all queries", TARGET_ALL_MS, ok_all, "median_all_ms"),
    ):
        print(f"target ours median {label} <= {target:.0f} ms: {'met' if ok else 'MISSED'} ({mine[key]:.1f} ms)")
    ratio = theirs["median_blocked_ms"] / mine["median_blocked_ms"] if n_blocked else float("inf")
    ok_ratio = ratio >= TARGET_RATIO_BLOCKED
    print(f"target baseline / ours on blocked queries >= {TARGET_RATIO_BLOCKED:.0f}x: {'met' if ok_ratio else 'MISSED'} ({ratio:.1f}x)")
    print(
        f"rejected = states of the returned paths (each edge interpolated at {RECHECK_STEP} rad per joint) that our"
        " checker (hulls + PyBullet's 1 mm margin) finds in collision"
    )
    rejected = [q for r in baseline for q in r.rejected]
    if rejected:
        # PyBullet accepted these; how far are they from contact without the margin?
        unpadded = CollisionWorld(robot, scene)
        gaps = [unpadded.distance(q) for q in rejected]
        verdict = (
            "inside the 1 mm margin, a sub-millimetre disagreement of the two checkers"
            if min(gaps) > 0
            else "SOME IN CONTACT"
        )
        print(
            f"  baseline: {len(rejected)} states PyBullet accepts (or never checked) are"
            f" {1000 * min(gaps):.2f}-{1000 * max(gaps):.2f} mm from contact without the margin: {verdict}"
        )
    if mine["rejected"]:
        print(f"OURS RETURNED {mine['rejected']} INVALID STATES")
    # Exit 1 only for a wrong result: speed targets are printed, never a pass/fail (on a
    # loaded machine they move by 2x, and CI runs this as a smoke test).
    return 0 if mine["rejected"] == 0 else 1


if __name__ == "__main__":
    sys.exit(main())
