"""Tool use with the L-shaped hook (Text2Motion's TableEnv): pull a box into reach, push one under the rack.

The hook's frame: the handle runs along +x from the origin, the head sits at the far end
and extends along +y (see ``domains/tableenv``). Both skills hold the hook, lower it onto
the table :data:`GAP` behind the box, close the gap until the head touches the box, slide
it in a straight line by the planned displacement (the box moves with it by contact), back
off by :data:`GAP` and lift it again.

The gap is closed in a segment of its own (an ``approach``, the box standing still) so
that the recorded slide (``push``/``pull``, the box moving with the tcp) starts in contact:
under physics the hook then travels ``GAP + delta`` and a box moved only by contact ends
``delta`` from where it was (less :data:`TOUCH`, the 1 mm the model keeps the solids
apart), the pose the effect model predicts.

The head lies flush on the box face nearest to the slide direction (:func:`facing_for`):
a flat head that met a turned box's corner would square the box up to itself as it pushed,
turning it and leaving it a centimetre or two off the planned pose under physics. Flush,
the box slides along the direction without turning while the angle stays inside the
hook-box friction cone (:data:`FLUSH_ANGLE`); beyond it the head meets the corner. The gap is
measured to the box's extreme point against the face's normal, not to its bounding box, so
the head does touch the box when the gap is closed.
"""

from __future__ import annotations

from dataclasses import dataclass, replace
from typing import Any, Iterator

import numpy as np

from tamp.verify.skills import SkillImplementation, StepOutcome, register_skill
from skills.grasping import aabb, bottom_offset, lift, top_of
from skills.legs import Leg, reach_then
from skills.manipulation import TABLE, follow_hand
from tamp.geometry.scene import Body, Box, Compound, Scene
from tamp.geometry.shapes import to_trimesh
from tamp.geometry.transforms import Pose, rpy_to_quat

HOVER = 0.08  # how high the hook travels above the table before it is lowered (m)
GAP = 0.01  # clearance between the hook head and the box before the slide (m)
REACH = 0.55  # where a pulled box ends, as a planar distance from the robot base (m)
SWEEP_STEP = 0.01  # the slid box is checked against the scene at least this often on its way (m)
BACK_OFF = GAP  # how far the hook backs away from the moved box before it is lifted (m)
TOUCH = 1e-3  # the gap the closing motion leaves (m): exactly touching solids may read as colliding
FLUSH_ANGLE = 0.4  # rad: the head lies flush on a box face this far off the slide (inside the friction cone)
OVERSAMPLE = 4  # box goals drawn per goal tried (see _Slide.sample)


def head_geometry(shape: Compound) -> tuple[float, float, float]:
    """(x of the head's centre, its half thickness along x, y of its middle) in the hook frame."""
    boxes = [(part, pose) for part, pose in shape.parts if isinstance(part, Box)]
    handle = max(boxes, key=lambda item: item[0].size[0])
    head = max((b for b in boxes if b is not handle), key=lambda item: item[1].position[0])
    part, pose = head
    return pose.position[0], part.size[0] / 2, pose.position[1]


def extent_behind(body: Body, direction: np.ndarray) -> float:
    """How far ``body`` reaches from its origin against the planar unit ``direction`` (m):
    where a pusher moving along ``direction`` first touches it."""
    vertices = np.asarray(to_trimesh(body.shape).vertices)
    offsets = vertices @ body.pose.matrix()[:3, :3].T
    return float(np.max(-(offsets[:, :2] @ direction)))


def flush_normal(body: Body, direction: np.ndarray) -> np.ndarray | None:
    """The outward normal of the box face turned most toward ``direction`` (a planar unit
    vector) when it is within :data:`FLUSH_ANGLE` of it, else None (and None for a non-box)."""
    if not isinstance(body.shape, Box):
        return None
    axes = body.pose.matrix()[:2, :2].T  # rows: the box's x and y axes, in the table plane
    axes = axes / np.linalg.norm(axes, axis=1, keepdims=True)
    normals = np.concatenate([axes, -axes])
    best = normals[int(np.argmax(normals @ direction))]
    return best if float(best @ direction) >= np.cos(FLUSH_ANGLE) else None


def facing_for(body: Body, direction: np.ndarray) -> np.ndarray:
    """The unit normal the head's face takes to slide ``body`` along ``direction``: a box
    face's (:func:`flush_normal`: the head lies flush on it), else ``direction`` itself (the
    head meets a corner)."""
    normal = flush_normal(body, direction)
    return direction if normal is None else normal


def _flush(body: Body, delta: np.ndarray) -> bool:
    return flush_normal(body, delta / np.linalg.norm(delta)) is not None


def hook_pose_for(box_xy: np.ndarray, facing: np.ndarray, box_half: float, shape: Compound, z: float,
                  push: bool) -> Pose:  # fmt: skip
    """The hook pose with its head :data:`GAP` behind the box, its face's normal ``facing``.

    Pulling: the handle points against ``facing`` (the head is behind the box, on its far
    side); pushing: the handle points along it (the head is behind the box on the near side).
    ``box_half``: how far the box reaches from its centre against ``facing``.
    """
    head_x, head_half, head_y = head_geometry(shape)
    x_axis = facing if push else -facing
    yaw = float(np.arctan2(x_axis[1], x_axis[0]))
    along = head_x + head_half + box_half + GAP if push else head_x - head_half - box_half - GAP
    rot = np.array([[np.cos(yaw), -np.sin(yaw)], [np.sin(yaw), np.cos(yaw)]])
    origin = box_xy - rot @ np.array([along, head_y])
    return Pose((float(origin[0]), float(origin[1]), z), rpy_to_quat(0.0, 0.0, yaw))


@dataclass(frozen=True)
class SlideGeometry:
    """A pull or push as planned: the box's displacement and where the hook starts."""

    box: str
    hook: str
    delta: np.ndarray  # the box's planned displacement in the table plane (m)
    facing: np.ndarray  # unit normal of the head's face in the table plane (see facing_for)
    hook_start: Pose  # the hook GAP behind the box, lowered onto the table


class _Slide(SkillImplementation):
    """Shared by pull and push: place the hook at the box, slide, lift."""

    push = False

    def target(self, scene: Scene, args: tuple[str, ...], rng: np.random.Generator) -> np.ndarray:
        raise NotImplementedError

    def sample(self, ctx, scene: Scene, args) -> Iterator[dict[str, Any]]:
        """Box goals, those the head can slide the box to lying flush on a face first
        (:data:`OVERSAMPLE` times as many drawn): a box pushed on a corner turns."""
        body = scene.body(args[0])
        start = np.asarray(body.pose.position[:2])
        count = ctx.options.samples_per_step
        goals = [self.target(scene, args, ctx.rng) for _ in range(OVERSAMPLE * count)]
        goals = [g for g in goals if g is not None and np.linalg.norm(g - start) > 0.02]
        goals.sort(key=lambda g: not _flush(body, g - start))  # stable: random order within each group
        for goal in goals[:count]:
            yield {"box_goal": goal}

    def plan_geometry(self, scene: Scene, args, params) -> "SlideGeometry":
        box, hook = args[0], args[1]
        body, tool = scene.body(box), scene.body(hook)
        start = np.asarray(body.pose.position[:2])
        goal = np.asarray(params["box_goal"])
        delta = goal - start
        facing = facing_for(body, delta / np.linalg.norm(delta))
        half = extent_behind(body, facing)
        z = top_of(scene.body(TABLE)) + bottom_offset(tool) + 1e-3  # the hook slides on the table
        return SlideGeometry(box, hook, delta, facing, hook_pose_for(start, facing, half, tool.shape, z, self.push))

    def effect(self, ctx, scene: Scene, args, params) -> Scene:
        box, delta = args[0], self.plan_geometry(scene, args, params).delta
        moved = scene.body(box).pose
        new_box = Pose((moved.position[0] + delta[0], moved.position[1] + delta[1], moved.position[2]), moved.quat)
        return scene.with_pose(box, new_box)

    def check(self, ctx, scene: Scene, args, params) -> StepOutcome:
        box, hook = args[0], args[1]
        if scene.held is None or scene.held.body != hook:
            return StepOutcome(False, f"the hand does not hold {hook}")
        slide = self.plan_geometry(scene, args, params)
        delta = slide.delta
        after = self.effect(ctx, scene, args, params)
        blocked = [b for b in ctx.use(after).body_contacts(box) if b not in (TABLE, hook)]
        if blocked:
            return StepOutcome(False, f"{box} would end in collision with {blocked[0]}")
        hit = _sweep_hit(ctx, scene, box, hook, delta)
        if hit is not None:
            return StepOutcome(False, f"{box} would hit {hit} on its way")
        to_tcp = scene.held.hand_to_object.inverse().matrix()
        slide_start = slide.hook_start.matrix() @ to_tcp
        # The gap closes and reopens along the face's normal (the hook moves along its own
        # handle, which keeps its clearance from a pulled box); the slide itself is ``delta``.
        touch = _shifted(slide_start, slide.facing * (GAP - TOUCH))
        slide_end = _shifted(touch, delta)
        backed = _shifted(slide_end, -slide.facing * (BACK_OFF - TOUCH))
        hover = lift(slide_start, HOVER)
        # The head touching the box is the intended contact: while the gap closes, during the
        # slide (the box moves with the hook) and while the hook backs straight away from it,
        # the box is left out of the collision world (the slid box itself is swept by _sweep_hit).
        legs = [
            Leg("approach", scene, slide_start, f"lowering {hook} next to {box}", held=hook),
            Leg("approach", _without(scene, box), touch, f"moving {hook} against {box}", held=hook),
            Leg(self.name, _without(scene, box), slide_end, f"sliding {box} with {hook}", held=hook, pushed=box),
            Leg("retreat", _without(after, box), backed, f"backing {hook} off {box}", held=hook),
            Leg("retreat", after, lift(backed, HOVER), f"lifting {hook} after moving {box}", held=hook),
        ]
        planned = reach_then(ctx, scene, hover, legs, reach=f"carrying {hook} to {box}", kind="transfer", held=hook,
                             no_ik=f"no IK solution to hold {hook} at {box}")  # fmt: skip
        if isinstance(planned, StepOutcome):
            return planned
        segments, q = planned
        return StepOutcome(True, scene=follow_hand(ctx, after, q), segments=segments, params=params)


def _sweep_hit(ctx, scene: Scene, box: str, hook: str, delta: np.ndarray) -> str | None:
    """A body the slid box runs into between its start and end (the slide leg leaves the
    box out of the collision world, and a rack leg can stand in its way), or None."""
    pose = scene.body(box).pose
    n = max(1, int(np.ceil(float(np.linalg.norm(delta)) / SWEEP_STEP)))
    for k in range(1, n):
        x, y, z = pose.position
        moved = Pose((x + delta[0] * k / n, y + delta[1] * k / n, z), pose.quat)
        hits = [b for b in ctx.use(scene.with_pose(box, moved)).body_contacts(box) if b not in (TABLE, hook)]
        if hits:
            return hits[0]
    return None


def _shifted(t: np.ndarray, xy: np.ndarray) -> np.ndarray:
    """``t`` translated by ``xy`` in the world's horizontal plane."""
    out = t.copy()
    out[:2, 3] += xy
    return out


def _without(scene: Scene, name: str) -> Scene:
    return replace(scene, bodies={n: b for n, b in scene.bodies.items() if n != name})


@register_skill("pull")
class Pull(_Slide):
    """``(pull box hook)``: drag an out-of-reach box toward the robot until it is in reach."""

    name = "pull"
    push = False

    def target(self, scene: Scene, args, rng) -> np.ndarray:
        base = np.asarray(scene.robot.base.position[:2])
        start = np.asarray(scene.body(args[0]).pose.position[:2])
        away = start - base
        distance = np.linalg.norm(away)
        end = REACH + rng.uniform(-0.05, 0.05)
        if distance <= end:
            return None
        return base + away / distance * end


@register_skill("push")
class Push(_Slide):
    """``(push box hook rack)``: slide a box along the table until it is under the rack."""

    name = "push"
    push = True

    def target(self, scene: Scene, args, rng) -> np.ndarray:
        rack = scene.body(args[2])
        low, high = aabb(rack)
        margin = 0.05
        return rng.uniform(low[:2] + margin, high[:2] - margin)
