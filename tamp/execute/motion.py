"""The motion of the next skill, verified from the scene as observed.

A plan's motions were verified from the scene the planner saw; after a skill has run in
physics (a box settled a few millimetres off, a fault moved something) they no longer
start where the robot is. Before every skill the remaining steps are verified again from
the observed scene, and the first step's record (the plan JSON ``geometry.steps[i]``
format) is what the policy follows. The next :data:`LOOKAHEAD` steps are verified with it,
so that its choices (a grasp, a placement) leave the steps after it feasible; not the whole
rest of the plan, which would make a plan of n skills cost O(n^2) verifications (a step's
motion is what the later steps depend on, and they are verified again in their turn).
"""

from __future__ import annotations

import math
import time
from dataclasses import dataclass

import numpy as np

from tamp.deadline import Deadline
from tamp.geometry.scene import Scene
from tamp.plan import Step
from tamp.verify.context import GeometryContext, VerifyOptions
from tamp.verify.replay import replay_data
from tamp.verify.verifier import verify

LOOKAHEAD = 2  # steps verified after the next one (a pick's grasp must suit the place, the pull after it)
BACK_OFF = (0.03, 0.06, 0.10)  # m: tcp lifts tried, straight up, to get out of a collision


@dataclass
class SkillMotion:
    """The next skill's verified motion, or why there is none from the observed scene."""

    ok: bool
    record: dict | None = None  # plan JSON step record of the first remaining step
    scene_after: Scene | None = None  # the effect model's scene after that step
    reason: str = ""
    seconds: float = 0.0


class MotionPlanner:
    """Verifies remaining steps from observed scenes; one geometry context for a whole run
    (the robot model, collision world and unreachable-target cache carry over: the robot's
    base and the set of bodies never change during an execution)."""

    def __init__(self, scene: Scene, seed: int, options: VerifyOptions | None = None,
                 lookahead: int = LOOKAHEAD) -> None:  # fmt: skip
        self.options = options or VerifyOptions()
        self.lookahead = lookahead
        self.ctx = GeometryContext(scene, self.options, seed)

    def next_motion(self, scene: Scene, steps: list[Step], deadline: Deadline) -> SkillMotion:
        """The motion of ``steps[0]`` from ``scene``, with the next ``lookahead`` steps verified after it."""
        start = time.perf_counter()
        self.ctx.scene = scene  # pick's "has this box moved" test and replay_data read it
        self.ctx.deadline = deadline.child(self.options.time_limit)
        verification = verify(self.ctx, scene, steps[: 1 + self.lookahead])
        seconds = time.perf_counter() - start
        if not verification.ok:
            reason = f"no motion from the observed scene: {verification.message()}"
            return SkillMotion(False, reason=reason, seconds=seconds)
        record = replay_data(self.ctx, verification)["steps"][0]
        return SkillMotion(True, record, verification.steps[0].scene_after, seconds=seconds)

    def start_collision(self, scene: Scene) -> str | None:
        """What the robot (or the object it holds) is in collision with at the observed
        configuration, or None: no motion can start there (a slipped box pressed on its support)."""
        self.ctx.use(scene)
        return self.ctx.explain(scene.robot.q)

    def back_off(self, scene: Scene, deadline: Deadline) -> tuple[dict, float] | None:
        """A motion record (one ``retreat`` segment, held object kept) lifting the tcp straight
        up to the first height of :data:`BACK_OFF` with a collision-free configuration, and
        that height; None when there is none. Joint-space interpolation: the start is in
        collision, so the path out of it cannot be collision-checked from its first state."""
        self.ctx.scene, self.ctx.deadline = scene, deadline.child(self.options.time_limit)
        q0 = np.asarray(scene.robot.q, dtype=float)
        start = self.ctx.robot.tcp(q0)
        for height in BACK_OFF:
            target = start.copy()
            target[2, 3] += height
            q = self.ctx.ik(scene, target, q0)
            if q is None:
                continue
            n = max(2, math.ceil(float(np.abs(q - q0).max()) / self.options.resolution) + 1)
            held = scene.held.body if scene.held is not None else None
            segment = {"kind": "retreat", "held": held, "grasp": None, "pushed": None, "contact": None,
                       "waypoints": np.linspace(q0, q, n).tolist()}  # fmt: skip
            return {"segments": [segment], "scene": {"held": None if held is None else {"body": held}}}, height
        return None
