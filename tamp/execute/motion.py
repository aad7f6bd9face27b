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

import time
from dataclasses import dataclass

from tamp.deadline import Deadline
from tamp.geometry.scene import Scene
from tamp.plan import Step
from tamp.verify.context import GeometryContext, VerifyOptions
from tamp.verify.replay import replay_data
from tamp.verify.verifier import verify

LOOKAHEAD = 2  # steps verified after the next one (a pick's grasp must suit the place, the pull after it)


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

    def __init__(self, scene: Scene, seed: int, options: VerifyOptions | None = None, lookahead: int = LOOKAHEAD) -> None:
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
            return SkillMotion(False, reason=f"no motion from the observed scene: {verification.message()}", seconds=seconds)
        record = replay_data(self.ctx, verification)["steps"][0]
        return SkillMotion(True, record, verification.steps[0].scene_after, seconds=seconds)
