"""What skills share while a plan is verified: robot model, collision world, options, rng, budget."""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from tamp.deadline import Deadline
from tamp.geometry.collision import CollisionWorld
from tamp.geometry.ik import solve_ik
from tamp.geometry.motion import MotionResult, cartesian_path, plan_motion
from tamp.geometry.robot import RobotModel
from tamp.geometry.scene import Scene


@dataclass
class VerifyOptions:
    """Budgets and resolutions of geometric verification."""

    samples_per_step: int = 6  # parameter samples tried per step before backtracking
    samples_per_plan: int = 48  # backtracking is exponential in depth: cap the samples per candidate plan
    motion_planner: str = "RRTConnect"
    # A motion query's budget: states checked by the sampling planner (tamp.geometry.motion,
    # "Budgets"), so that a seeded verification gives the same answer on an idle machine and
    # a loaded one. 40,000 is about 1 s of RRTConnect on one idle core of the 2-core machine
    # (2026-12-21: timed-out queries checked 29-42 thousand states in their 1 s; solved ones
    # at most 33 thousand). None: the time limit alone, as before.
    motion_check_limit: int | None = 40_000
    motion_time_limit: float = 10.0  # per motion query (s): the wall-clock cap behind the check budget
    resolution: float = 0.05  # joint-space waypoint spacing (rad)
    approach: float = 0.10  # pre-grasp / pre-place height above the grasp (m)
    ik_restarts: int = 8
    time_limit: float = 30.0  # for the whole verification (s) when the caller's deadline is unbounded or later


@dataclass
class GeometryStats:
    ik_calls: int = 0
    motion_plans: int = 0
    cartesian_paths: int = 0
    samples: int = 0
    steps_checked: int = 0


class BudgetExceeded(Exception):
    """The verification ran out of time."""


@dataclass
class GeometryContext:
    """Per-verification state: one robot model and collision world, a seeded rng, statistics.

    ``deadline``: the planning call's (or a child of it); without one, ``options.time_limit``
    from now. The owner may replace it with another child of the same call's deadline
    (an LLM planner gives each verification its own sub-budget)."""

    scene: Scene
    options: VerifyOptions = field(default_factory=VerifyOptions)
    seed: int | None = 0
    deadline: Deadline | None = None

    def __post_init__(self) -> None:
        self.robot = RobotModel.load(self.scene.robot.urdf, self.scene.robot.base)
        self.world = CollisionWorld(self.robot, self.scene)
        self.rng = np.random.default_rng(self.seed)
        self.stats = GeometryStats()
        if self.deadline is None:
            self.deadline = Deadline.after(self.options.time_limit)
        # tcp targets IK found no solution for, even ignoring collisions (the robot's base
        # never moves, so that holds for the whole verification): asked again on every
        # backtracking round, each a full set of restarts.
        self._unreachable: set[bytes] = set()

    def check_budget(self) -> None:
        if self.deadline.expired():
            raise BudgetExceeded(f"verification budget ({self.deadline.describe()}) used up")

    # -- collision --------------------------------------------------------------
    def use(self, scene: Scene) -> CollisionWorld:
        """The collision world set to ``scene``."""
        self.world.set_scene(scene)
        return self.world

    def explain(self, q) -> str | None:
        contact = self.world.check(np.asarray(q, dtype=float))
        return None if contact is None else f"{contact.a} in collision with {contact.b}"

    # -- kinematics and motion ----------------------------------------------------
    @staticmethod
    def _target_key(target: np.ndarray) -> bytes:
        return np.round(np.asarray(target, dtype=float), 9).tobytes()

    def unreachable(self, target: np.ndarray) -> bool:
        """True when IK found no solution for the tcp ``target`` even ignoring collisions."""
        return self._target_key(target) in self._unreachable

    def ik(self, scene: Scene, target: np.ndarray, seed_q) -> np.ndarray | None:
        """A collision-free IK solution for the tcp ``target`` in ``scene``, or None."""
        self.check_budget()  # a skill's check makes several IK calls before its first motion
        self.stats.ik_calls += 1
        key = self._target_key(target)
        if key in self._unreachable:
            return None
        world = self.use(scene)
        for _ in range(2):  # a second round of restarts when the first answer collides
            q = solve_ik(self.robot, target, seed_q=np.asarray(seed_q, dtype=float), rng=self.rng,
                         restarts=self.options.ik_restarts)  # fmt: skip
            if q is None:
                self._unreachable.add(key)
                return None
            if world.valid(q):
                return q
            seed_q = None
        return None

    def move(self, scene: Scene, start, goal) -> MotionResult:
        """A collision-free joint-space motion in ``scene`` (the held object moves with the hand)."""
        self.check_budget()
        self.stats.motion_plans += 1
        world = self.use(scene)
        return plan_motion(
            world.valid,
            np.asarray(start, dtype=float),
            np.asarray(goal, dtype=float),
            self.robot.lower,
            self.robot.upper,
            planner=self.options.motion_planner,
            time_limit=self.deadline.cap(self.options.motion_time_limit),  # never past the call's deadline
            resolution=self.options.resolution,
            seed=int(self.rng.integers(1 << 31)),
            explain=self.explain,
            valid_batch=world.check_batch,
            check_limit=self.options.motion_check_limit,
        )

    def linear(self, scene: Scene, start, target: np.ndarray) -> MotionResult:
        """A straight-line tcp motion to ``target`` (approach and retreat)."""
        self.check_budget()
        self.stats.cartesian_paths += 1
        world = self.use(scene)
        return cartesian_path(self.robot, np.asarray(start, dtype=float), target, world.valid,
                              explain=self.explain, valid_batch=world.check_batch)  # fmt: skip
