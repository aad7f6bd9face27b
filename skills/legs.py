"""The motion pattern every skill shares: reach a pre-pose, then straight-line legs.

A skill solves IK for its pre-pose (above a grasp, a placement, the hook's start), plans
its straight-line legs from there (approach, slide, retreat), and only then the joint-space
motion from the current configuration to the pre-pose: the cheap checks fail first.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from tamp.verify.skills import Segment, StepOutcome
from tamp.geometry.scene import Scene


@dataclass
class Leg:
    """A straight-line tcp motion to ``target`` in ``scene`` (which says what is held or gone)."""

    kind: str
    scene: Scene
    target: np.ndarray
    what: str  # for the failure reason, e.g. "approach to red"
    held: str | None = None
    pushed: str | None = None


def reach_then(ctx, scene: Scene, pre: np.ndarray, legs: list[Leg], *, reach: str, kind: str, no_ik: str,
               held: str | None = None, fixed_pre: bool = False) -> tuple[list[Segment], np.ndarray] | StepOutcome:  # fmt: skip
    """Segments (the ``kind`` motion to ``pre``, then each leg) and the final joint values, or the failure.

    ``fixed_pre``: ``pre`` is the same whatever the earlier steps chose, so a pre-pose out
    of the arm's reach (no IK even ignoring collisions) is an independent failure.
    """
    q0 = np.asarray(scene.robot.q)
    q_pre = ctx.ik(scene, pre, q0)
    if q_pre is None:
        return StepOutcome(False, no_ik, independent=fixed_pre and ctx.unreachable(pre))
    q, segments = q_pre, []
    for leg in legs:
        motion = ctx.linear(leg.scene, q, leg.target)
        if motion.path is None:
            return StepOutcome(False, f"{leg.what}: {motion.reason}")
        segments.append(Segment(leg.kind, motion.path, held=leg.held, pushed=leg.pushed))
        q = motion.path[-1]
    motion = ctx.move(scene, q0, q_pre)
    if motion.path is None:
        return StepOutcome(False, f"{reach}: {motion.reason}")
    return [Segment(kind, motion.path, held=held), *segments], q
