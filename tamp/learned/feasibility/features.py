"""Object-centric features of one skill application ``(skill args...)`` with parameters in a scene.

Everything is expressed in the robot base frame (x forward, y left, yaw about z), so a model
trained on one base pose transfers to scenes with the robot elsewhere. Per argument object:

- ``pos``  x, y, z of the object relative to the robot base, its planar distance, sin/cos of yaw
- ``size`` the extents of its axis-aligned bounding box (x, y, z)
- ``near`` distance to the nearest other movable body, how many bodies are within 8 cm
  (planar), and how high the tallest other body stacked on its footprint rises above it

then the hand (empty?, holds argument 0?, held object's size, and the grasp: the object's
position and yaw in the hand frame), the arm's joint values, and the skill's continuous
parameters by sorted key:

- a grasp pose: its position and sin/cos of its yaw (already in the object frame)
- a placement pose: the same in the base frame, plus its clearance (planar distance to the
  nearest other movable body)
- a 2-d point (a pull/push goal): relative to the base and to argument 0, with its clearance

A skill has a fixed arity, and its sampler always yields the same parameter keys, so the
feature vector of a skill has a fixed length: :func:`feature_names` lists it.
"""

from __future__ import annotations

from functools import lru_cache
from typing import Any

import numpy as np

from tamp.geometry.scene import Body, Scene
from tamp.geometry.transforms import Pose

OBJECT_FEATURES = ("x", "y", "z", "dist", "sin_yaw", "cos_yaw", "size_x", "size_y", "size_z", "nearest", "crowd", "above")
HAND_FEATURES = ("hand_empty", "holds_arg0", "held_x", "held_y", "held_z",
                 "grasp_x", "grasp_y", "grasp_z", "grasp_sin_yaw", "grasp_cos_yaw")  # fmt: skip
NEAR_RADIUS = 0.08
JOINTS = 7


@lru_cache(maxsize=4096)
def _extents(body: Body) -> tuple[np.ndarray, np.ndarray]:
    from tamp.geometry.shapes import aabb  # trimesh: only when features are computed

    return aabb(body)


def _base(scene: Scene) -> tuple[np.ndarray, float]:
    base = scene.robot.base
    return np.asarray(base.position, dtype=float), float(base.yaw)


def _to_base(point: np.ndarray, base_xyz: np.ndarray, base_yaw: float) -> np.ndarray:
    """A world point (2-d or 3-d) in the robot base frame."""
    d = np.asarray(point, dtype=float) - base_xyz[: len(point)]
    c, s = np.cos(-base_yaw), np.sin(-base_yaw)
    out = d.copy()
    out[0], out[1] = c * d[0] - s * d[1], s * d[0] + c * d[1]
    return out


def object_features(scene: Scene, name: str) -> list[float]:
    base_xyz, base_yaw = _base(scene)
    body = scene.body(name)
    low, high = _extents(body)
    rel = _to_base(np.asarray(body.pose.position, dtype=float), base_xyz, base_yaw)
    yaw = body.pose.yaw - base_yaw
    others = [b for n, b in scene.bodies.items() if n != name and b.movable]
    centre = (low + high) / 2
    nearest, crowd, above = 1.0, 0, 0.0
    for other in others:
        o_low, o_high = _extents(other)
        o_centre = (o_low + o_high) / 2
        planar = float(np.linalg.norm(o_centre[:2] - centre[:2]))
        nearest = min(nearest, float(np.linalg.norm(o_centre - centre)))
        crowd += planar < NEAR_RADIUS
        overlaps = np.all(o_centre[:2] > low[:2]) and np.all(o_centre[:2] < high[:2])
        if overlaps and o_low[2] >= high[2] - 0.01:
            above = max(above, float(o_high[2] - high[2]))
    return [
        *rel.tolist(),
        float(np.linalg.norm(rel[:2])),
        float(np.sin(yaw)),
        float(np.cos(yaw)),
        *(high - low).tolist(),
        nearest,
        float(crowd),
        above,
    ]


def hand_features(scene: Scene, args: tuple[str, ...]) -> list[float]:
    if scene.held is None:
        return [1.0] + [0.0] * (len(HAND_FEATURES) - 1)
    low, high = _extents(scene.body(scene.held.body))
    holds_arg0 = float(bool(args) and scene.held.body == args[0])
    grasp = scene.held.hand_to_object  # how the object is held decides what a tool can reach
    yaw = grasp.yaw
    return [0.0, holds_arg0, *(high - low).tolist(), *np.asarray(grasp.position, dtype=float).tolist(),
            float(np.sin(yaw)), float(np.cos(yaw))]  # fmt: skip


def _clearance(scene: Scene, point: np.ndarray, moving: str | None) -> float:
    """Planar distance from a target point to the nearest other movable body (capped at 1 m):
    a placement or a push next to another box collides where an open one does not."""
    best = 1.0
    for name, body in scene.bodies.items():
        if body.movable and name != moving:
            low, high = _extents(body)
            best = min(best, float(np.linalg.norm((low[:2] + high[:2]) / 2 - point[:2])))
    return best


def _param_value_features(value: Any, scene: Scene, args: tuple[str, ...], key: str) -> list[float]:
    base_xyz, base_yaw = _base(scene)
    moving = args[0] if args else None
    if isinstance(value, Pose):
        pos = np.asarray(value.position, dtype=float)
        yaw = value.yaw
        if key == "grasp":  # already in the object frame
            return [*pos.tolist(), float(np.sin(yaw)), float(np.cos(yaw))]
        clear = _clearance(scene, pos, moving)
        pos = _to_base(pos, base_xyz, base_yaw)  # a placement in the world: in the base frame
        yaw -= base_yaw
        return [*pos.tolist(), float(np.sin(yaw)), float(np.cos(yaw)), clear]
    arr = np.asarray(value, dtype=float).ravel()
    if arr.size == 2:  # a planar goal (pull / push)
        rel = _to_base(arr, base_xyz, base_yaw)
        start = np.asarray(scene.body(args[0]).pose.position[:2], dtype=float) if args else base_xyz[:2]
        delta = arr - start
        return [*rel.tolist(), *delta.tolist(), float(np.linalg.norm(delta)), _clearance(scene, arr, moving)]
    return arr.tolist()


def _param_value_names(value: Any, key: str) -> list[str]:
    if isinstance(value, Pose):
        names = ("x", "y", "z", "sin_yaw", "cos_yaw") + (() if key == "grasp" else ("clearance",))
        return [f"{key}.{n}" for n in names]
    arr = np.asarray(value, dtype=float).ravel()
    if arr.size == 2:
        return [f"{key}.{n}" for n in ("x", "y", "dx", "dy", "dist", "clearance")]
    return [f"{key}.{i}" for i in range(arr.size)]


def param_features(scene: Scene, args: tuple[str, ...], params: dict[str, Any] | None) -> list[float]:
    out: list[float] = []
    for key in sorted(params or {}):
        out.extend(_param_value_features(params[key], scene, args, key))
    return out


def featurize(scene: Scene, skill: str, args: tuple[str, ...], params: dict[str, Any] | None) -> np.ndarray:
    """The feature vector (float32) of ``(skill args...)`` with ``params`` in ``scene``."""
    feats: list[float] = []
    for name in args:
        feats.extend(object_features(scene, name))
    feats.extend(hand_features(scene, args))
    q = list(scene.robot.q)[:JOINTS]
    feats.extend(q + [0.0] * (JOINTS - len(q)))
    feats.extend(param_features(scene, args, params))
    return np.asarray(feats, dtype=np.float32)


def feature_names(skill: str, arity: int, params: dict[str, Any] | None) -> list[str]:
    """Names of :func:`featurize`'s entries for a skill of ``arity`` with ``params``' keys."""
    names = [f"arg{i}.{f}" for i in range(arity) for f in OBJECT_FEATURES]
    names += list(HAND_FEATURES)
    names += [f"q{i}" for i in range(JOINTS)]
    for key in sorted(params or {}):
        names += _param_value_names(params[key], key)
    return names
