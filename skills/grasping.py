"""Grasp and placement geometry shared by the manipulation skills.

The hand frame is the tool-centre point (between the fingertips, z out of the gripper,
fingers closing along y). Grasps are top-down: the tcp z axis points down.
"""

from __future__ import annotations

from functools import lru_cache

import numpy as np

from tamp.geometry.scene import Body, Box, Compound, Cylinder, Scene
from tamp.geometry.shapes import aabb as _mesh_aabb
from tamp.geometry.shapes import to_trimesh
from tamp.geometry.transforms import Pose, rpy_to_quat

TOP_DOWN = Pose((0.0, 0.0, 0.0), rpy_to_quat(np.pi, 0.0, 0.0))  # tcp z = -world z
MAX_OPENING = 0.075  # widest object the open gripper takes (m)


@lru_cache(maxsize=4096)
def aabb(body: Body) -> tuple[np.ndarray, np.ndarray]:
    """World-frame bounds of ``body`` (read-only arrays), remembered per body and pose:
    ``shapes.aabb`` builds a mesh each call (a hook's five boxes: ~4 ms), and the
    samplers ask for the same bodies on every backtracking round."""
    low, high = _mesh_aabb(body)
    low.setflags(write=False)
    high.setflags(write=False)
    return low, high


def lift(t: np.ndarray, dz: float) -> np.ndarray:
    """``t`` moved up (world z) by ``dz``."""
    out = t.copy()
    out[2, 3] += dz
    return out


def object_to_tcp(yaw: float, offset=(0.0, 0.0, 0.0)) -> Pose:
    """A top-down tcp pose in the object frame, rotated ``yaw`` about the object's z axis."""
    return Pose(tuple(offset), rpy_to_quat(0.0, 0.0, yaw)) @ TOP_DOWN


def grasp_candidates(body: Body, rng: np.random.Generator, count: int) -> list[Pose]:
    """Object-to-tcp transforms for top-down grasps of ``body``, most natural first."""
    shape = body.shape
    if isinstance(shape, Box):
        yaws = [k * np.pi / 2 for k in range(4) if _fits(shape.size[1 - (k % 2)])]
        poses = [object_to_tcp(y) for y in yaws]
    elif isinstance(shape, Cylinder):
        poses = [object_to_tcp(y) for y in rng.uniform(-np.pi, np.pi, count)]
    elif isinstance(shape, Compound):
        poses = _handle_grasps(shape, rng, count)
    else:
        poses = [object_to_tcp(y) for y in rng.uniform(-np.pi, np.pi, count)]
    order = rng.permutation(len(poses))[: max(count, 1)]
    return [poses[i] for i in sorted(order)]


def _fits(width: float) -> bool:
    return width <= MAX_OPENING


def _handle_grasps(shape: Compound, rng: np.random.Generator, count: int) -> list[Pose]:
    """Grasps along the longest box part of a compound (a hook's handle), across its width.

    Farthest from the other parts (the hook's head) first: the tool then reaches farthest
    and the hand stays clear of what the head touches (TableEnv task 4: a grasp near the
    head could not reach behind the far box, and every pull sample failed before the
    verifier backtracked to another grasp).
    """
    boxes = [(part, pose) for part, pose in shape.parts if isinstance(part, Box)]
    part, pose = max(boxes, key=lambda item: max(item[0].size[:2]))
    along_x = part.size[0] >= part.size[1]
    length = part.size[0] if along_x else part.size[1]
    offsets = rng.uniform(-0.3, 0.3, count) * length
    others = [p.position for b, p in shape.parts if b is not part]
    if others:
        head = pose.inverse() @ Pose(tuple(np.mean(others, axis=0)))  # in the handle's frame
        side = 1.0 if head.position[0 if along_x else 1] >= 0 else -1.0
        offsets = offsets[np.argsort(offsets * side)]
    out = []
    # A thin handle lies low: grip its upper half so the fingertips stay off the table.
    rise = max(0.0, 0.02 - part.size[2] / 2)
    for s in offsets:
        local = (s, 0.0, rise) if along_x else (0.0, s, rise)
        centre = pose @ Pose(local)
        yaw = 0.0 if along_x else np.pi / 2  # the fingers close along the tcp y axis: across the handle
        out.append(Pose(centre.position) @ object_to_tcp(yaw + pose.yaw))
    return out


def top_of(body: Body) -> float:
    return float(aabb(body)[1][2])


def bottom_offset(body: Body) -> float:
    """Height of the body's origin above its lowest point (at its current orientation)."""
    return float(body.pose.position[2] - aabb(body)[0][2])


def support_region(support: Body, margin: float) -> tuple[np.ndarray, np.ndarray]:
    """The xy rectangle of ``support``'s top, shrunk by ``margin``."""
    low, high = aabb(support)
    return low[:2] + margin, high[:2] - margin


def placements(
    scene: Scene,
    obj: str,
    support: str,
    rng: np.random.Generator,
    count: int,
    region: tuple[np.ndarray, np.ndarray] | None = None,
) -> list[Pose]:
    """Stable poses of ``obj`` resting on ``support``: xy in its top (or ``region``), yaw random.

    A block stacked on another block sits centred on it, aligned. Otherwise
    :data:`OVERSAMPLE` times ``count`` uniform positions are drawn and the ``count`` with
    the most clearance from the other bodies come first: a box put down beside another
    one (or a rack's leg) blocks later grasps and the hook's slides, which cost whole
    backtracking rounds to discover (TableEnv task 2: two boxes put down in the path of
    the push under the rack).
    """
    body, base = scene.body(obj), scene.body(support)
    z = top_of(base) + bottom_offset(body) + 1e-3
    if base.movable:  # stacking: centred and aligned, with a little jitter for backtracking
        out = []
        for i in range(count):
            jitter = rng.normal(0.0, 0.003, 2) if i else np.zeros(2)
            x, y = np.asarray(base.pose.position[:2]) + jitter
            out.append(Pose((float(x), float(y), z), rpy_to_quat(0.0, 0.0, base.pose.yaw)))
        return out
    margin = max(aabb(body)[1][:2] - aabb(body)[0][:2]) / 2 + 0.01
    low, high = support_region(base, margin)
    if region is not None:
        low, high = np.maximum(low, region[0]), np.minimum(high, region[1])
    if np.any(low >= high):
        return []
    xs = rng.uniform(low, high, size=(OVERSAMPLE * count, 2))
    yaws = rng.uniform(-np.pi / 4, np.pi / 4, OVERSAMPLE * count)
    others = [aabb(b) for name, b in scene.bodies.items() if name not in (obj, support)]
    best = np.argsort(-clearance(xs, others), kind="stable")[:count]
    return [Pose((float(x), float(y), z), rpy_to_quat(0.0, 0.0, float(yaw))) for (x, y), yaw in zip(xs[best], yaws[best])]


def never_placeable(
    scene: Scene, obj: str, support: str, region: tuple[np.ndarray, np.ndarray] | None = None
) -> bool:
    """True when :func:`placements` finds no room for ``obj`` on the fixed ``support``
    however ``obj`` is turned about the vertical (it is held upright, at a yaw that the
    earlier steps chose): the room left at the smallest margin any yaw gives is empty."""
    base = scene.body(support)
    if base.movable:
        return False
    margin = _smallest_margin(scene.body(obj).shape)
    low, high = support_region(base, margin)
    if region is not None:
        low, high = np.maximum(low, region[0]), np.minimum(high, region[1])
    return bool(np.any(low >= high))


@lru_cache(maxsize=256)
def _smallest_margin(shape) -> float:
    """A lower bound, over yaws, of the margin :func:`placements` keeps (half the largest
    xy extent of the upright shape, plus 1 cm)."""
    xy = np.asarray(to_trimesh(shape).vertices)[:, :2]
    step = np.pi / 360  # the extents repeat every quarter turn
    angles = np.arange(0.0, np.pi / 2 + step, step)
    rot = np.stack([np.cos(angles), -np.sin(angles), np.sin(angles), np.cos(angles)], axis=1).reshape(-1, 2, 2)
    turned = np.einsum("aij,nj->ani", rot, xy)
    largest = np.ptp(turned, axis=1).max(axis=1)
    # Between two sampled yaws an extent changes by at most the radius times the angle.
    slack = float(np.linalg.norm(xy, axis=1).max()) * step
    return float(largest.min()) / 2 + 0.01 - slack


#: Placement candidates drawn per placement returned (see :func:`placements`).
OVERSAMPLE = 4


def clearance(xy: np.ndarray, boxes: list[tuple[np.ndarray, np.ndarray]]) -> np.ndarray:
    """(N,) planar distance from each point to the nearest of the boxes' xy footprints (inf without boxes)."""
    out = np.full(len(xy), np.inf)
    for low, high in boxes:
        gap = np.maximum(np.maximum(low[:2] - xy, xy - high[:2]), 0.0)
        out = np.minimum(out, np.linalg.norm(gap, axis=1))
    return out
