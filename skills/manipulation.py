"""Pick and place (and the block-stacking skills of seed 001, which are pick and place too).

pick(obj):          transit to a pre-grasp above obj, approach down, grasp, retreat up.
place(obj, [on]):   transfer to a pre-place above the placement, lower, release, retreat.
stack(obj, base):   place obj centred on base.        unstack(obj, base): pick obj.
"""

from __future__ import annotations

from typing import Any, Iterator

import numpy as np

from tamp.verify.skills import SkillImplementation, StepOutcome, register_skill
from skills.grasping import grasp_candidates, lift, never_placeable, placements
from skills.legs import Leg, reach_then
from tamp.geometry.scene import Box, Grasp, Scene
from tamp.geometry.transforms import Pose

TABLE = "table"


def _held_pose(ctx, q, grasp: Grasp) -> Pose:
    return Pose.from_matrix(ctx.robot.tcp(q) @ grasp.hand_to_object.matrix())


def follow_hand(ctx, scene: Scene, q) -> Scene:
    """``scene`` with the arm at ``q`` and the held body where the hand holds it."""
    scene = scene.with_q(q)
    if scene.held is not None:
        scene = scene.with_pose(scene.held.body, _held_pose(ctx, q, scene.held))
    return scene


@register_skill("pick")
class Pick(SkillImplementation):
    """Top-down grasp of a movable body; params: ``grasp`` (object-to-tcp Pose)."""

    name = "pick"

    def sample(self, ctx, scene: Scene, args: tuple[str, ...]) -> Iterator[dict[str, Any]]:
        obj = args[0]
        for grasp in grasp_candidates(scene.body(obj), ctx.rng, ctx.options.samples_per_step):
            yield {"grasp": grasp}

    def effect(self, ctx, scene: Scene, args, params) -> Scene:
        obj = args[0]
        return scene.grasping(Grasp(obj, params["grasp"].inverse()))

    def check(self, ctx, scene: Scene, args, params) -> StepOutcome:
        obj = args[0]
        if scene.held is not None:
            return StepOutcome(False, f"the hand already holds {scene.held.body}")
        body = scene.body(obj)
        if not body.movable:
            return StepOutcome(False, f"{obj} is fixed")
        grasp_tcp = body.pose.matrix() @ params["grasp"].matrix()
        pre = lift(grasp_tcp, ctx.options.approach)
        held = self.effect(ctx, scene, args, params)
        legs = [Leg("approach", scene, grasp_tcp, f"approach to {obj}"), Leg("retreat", held, pre, f"lifting {obj}", held=obj)]
        # A box's grasps are a fixed set (grasp_candidates), so while the box has not moved
        # its pre-grasps are the same on every branch of the search.
        unmoved = isinstance(body.shape, Box) and ctx.scene.bodies.get(obj) == body
        planned = reach_then(ctx, scene, pre, legs, reach=f"transit to {obj}", kind="transit",
                             no_ik=f"no IK solution for the pre-grasp above {obj}", fixed_pre=unmoved)  # fmt: skip
        if isinstance(planned, StepOutcome):
            return planned
        segments, q = planned
        after = follow_hand(ctx, held, q)
        return StepOutcome(True, scene=after, segments=segments, params=params)


@register_skill("place")
class Place(SkillImplementation):
    """Put the held body down on a support (default: the table); params: ``pose`` of the body."""

    name = "place"

    def support(self, args: tuple[str, ...]) -> str:
        return args[1] if len(args) > 1 else TABLE

    def sample(self, ctx, scene: Scene, args) -> Iterator[dict[str, Any]]:
        obj, support = args[0], self.support(args)
        if support not in scene.bodies:
            return
        for pose in placements(scene, obj, support, ctx.rng, ctx.options.samples_per_step, self.region(ctx, scene)):
            yield {"pose": pose}

    def unsampleable(self, ctx, scene: Scene, args) -> bool:
        # A fixed support too small for the object at any yaw (the hook on the rack).
        support = self.support(args)
        if support not in scene.bodies or args[0] not in scene.bodies:
            return False
        return never_placeable(scene, args[0], support, self.region(ctx, scene))  # as sample() asks

    def region(self, ctx, scene: Scene):
        """Placements on the table stay where the arm reaches comfortably."""
        base = np.asarray(scene.robot.base.position[:2])
        return base + np.array([0.25, -0.45]), base + np.array([0.7, 0.45])

    def effect(self, ctx, scene: Scene, args, params) -> Scene:
        return scene.grasping(None).with_pose(args[0], params["pose"])

    def check(self, ctx, scene: Scene, args, params) -> StepOutcome:
        obj = args[0]
        if scene.held is None or scene.held.body != obj:
            return StepOutcome(False, f"the hand does not hold {obj}")
        placed = self.effect(ctx, scene, args, params)
        blocked = [b for b in ctx.use(placed).body_contacts(obj) if b != self.support(args)]
        if blocked:
            return StepOutcome(False, f"{obj} placed there would be in collision with {blocked[0]}")
        place_tcp = params["pose"].matrix() @ scene.held.hand_to_object.inverse().matrix()
        pre = lift(place_tcp, ctx.options.approach)
        legs = [Leg("approach", scene, place_tcp, f"lowering {obj}", held=obj), Leg("retreat", placed, pre, f"retreat from {obj}")]
        planned = reach_then(ctx, scene, pre, legs, reach=f"carrying {obj}", kind="transfer", held=obj,
                             no_ik=f"no IK solution above the placement of {obj}")  # fmt: skip
        if isinstance(planned, StepOutcome):
            return planned
        segments, q = planned
        return StepOutcome(True, scene=placed.with_q(q), segments=segments, params=params)


@register_skill("stack")
class Stack(Place):
    """``(stack a b)``: place a centred on block b."""

    name = "stack"

    def support(self, args: tuple[str, ...]) -> str:
        return args[1]


@register_skill("unstack")
class Unstack(Pick):
    """``(unstack a b)``: pick a off b."""

    name = "unstack"
