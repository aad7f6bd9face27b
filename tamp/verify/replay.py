"""Replay data: a verified plan as plain JSON, readable without tamp's code.

For every step: the scene at its start (each body's shape and pose, the arm and finger
joint values, the held object and its grasp) and its motion segments: joint waypoints,
finger values, the grasp of the object held during the segment and, for a pull or push,
the pose of the body moved by contact at every waypoint. ``tamp/schema/plan.schema.json``
documents every field; :mod:`tamp.plan_json` embeds this as ``geometry``.
"""

from __future__ import annotations

import copy
import hashlib
import os
from dataclasses import asdict
from importlib import metadata
from pathlib import Path
from typing import Iterator

import numpy as np
import pybullet_data

from tamp.verify.skills import Segment
from tamp.geometry.robot import FINGER_OPENING, TCP_LINK, TCP_OFFSET, RobotModel
from tamp.geometry.scene import Body, Box, Compound, Cylinder, Grasp, Mesh, Robot, Scene, Shape, Sphere
from tamp.geometry.transforms import Pose
from tamp.jsonable import to_json
from tamp.verify.context import GeometryContext
from tamp.verify.verifier import Verification, VerifiedStep

PYBULLET_DATA = "pybullet_data"  # root name: pybullet_data.getDataPath() of the recorded pybullet version
PROBLEM_DIR = "problem"  # root name: the directory of the problem file
WAYPOINT_DECIMALS = 6  # joint values in rad: 1e-6 rad moves the tcp by under a micrometre


# ---------------------------------------------------------------------- files


def file_ref(path: str, in_data: bool = False) -> dict:
    """A file as ``{"path", "root"}``: relative to pybullet_data where it lies there, else absolute (root null).

    ``in_data``: a relative ``path`` names a file in pybullet_data (as robot URDFs do);
    otherwise it is relative to the working directory (as a mesh of a problem read from text).
    """
    data_dir = Path(pybullet_data.getDataPath()).resolve()
    if in_data and not os.path.isabs(path):
        return {"path": Path(path).as_posix(), "root": PYBULLET_DATA}
    resolved = Path(path).resolve()
    if resolved.is_relative_to(data_dir):
        return {"path": resolved.relative_to(data_dir).as_posix(), "root": PYBULLET_DATA}
    return {"path": resolved.as_posix(), "root": None}


def resolve_ref(ref: dict, problem_dir: Path | None = None) -> str:
    """The local path of a :func:`file_ref` (``problem_dir``: where the problem file is here)."""
    if ref["root"] == PYBULLET_DATA:
        return str(Path(pybullet_data.getDataPath()) / ref["path"])
    if ref["root"] == PROBLEM_DIR:
        if problem_dir is None:
            raise ValueError(f"{ref['path']} is relative to the problem file: pass its directory")
        return str(problem_dir / ref["path"])
    return ref["path"]


def relative_paths(geometry: dict, problem_dir: Path | None) -> dict:
    """``geometry`` with every absolute file (URDF, meshes) made relative to ``problem_dir`` (root ``problem``)."""
    if problem_dir is None:
        return geometry
    geometry = copy.deepcopy(geometry)
    for holder, path_key, root_key in _file_fields(geometry):
        if holder[root_key] is None:
            holder[path_key] = Path(os.path.relpath(holder[path_key], problem_dir)).as_posix()
            holder[root_key] = PROBLEM_DIR
    return geometry


def _file_fields(geometry: dict) -> Iterator[tuple[dict, str, str]]:
    """(dict, path key, root key) of every file reference: the robot's URDF and each mesh."""
    yield geometry["robot"], "urdf", "urdf_root"
    scenes = [s["scene"] for s in geometry["steps"]] + [geometry["final_scene"]]
    shapes = [b["shape"] for scene in scenes for b in scene["bodies"]]
    while shapes:
        shape = shapes.pop()
        if shape["type"] == "mesh":
            yield shape, "path", "root"
        elif shape["type"] == "compound":
            shapes.extend(p["shape"] for p in shape["parts"])


def _sha256(path: str) -> str:
    return hashlib.sha256(Path(path).read_bytes()).hexdigest()


# ---------------------------------------------------------------------- writing


def shape_data(shape: Shape) -> dict:
    if isinstance(shape, Box):
        return {"type": "box", "size": list(shape.size)}
    if isinstance(shape, Cylinder):
        return {"type": "cylinder", "radius": shape.radius, "height": shape.height}
    if isinstance(shape, Sphere):
        return {"type": "sphere", "radius": shape.radius}
    if isinstance(shape, Mesh):
        return {"type": "mesh", **file_ref(shape.path), "scale": shape.scale}
    if isinstance(shape, Compound):
        return {"type": "compound", "parts": [{"shape": shape_data(s), "pose": p.to_list()} for s, p in shape.parts]}
    raise TypeError(f"not a shape: {shape!r}")


def body_data(body: Body) -> dict:
    return {
        "name": body.name,
        "movable": body.movable,
        "shape": shape_data(body.shape),
        "pose": body.pose.to_list(),  # x y z qx qy qz qw
        "color": list(body.color),
    }


def grasp_data(grasp: Grasp | None) -> dict | None:
    return None if grasp is None else {"body": grasp.body, "hand_to_object": grasp.hand_to_object.to_list()}


def scene_data(scene: Scene, fingers: list[float]) -> dict:
    return {
        "q": list(scene.robot.q),
        "fingers": list(fingers),
        "bodies": [body_data(b) for b in scene.bodies.values()],
        "held": grasp_data(scene.held),
    }


def finger_joints(robot: RobotModel) -> dict[str, float]:
    """The gripper's joints and the values the kinematics hold them at (open, within limits)."""
    return {j.name: float(np.clip(FINGER_OPENING, j.lower, j.upper)) for j in robot.joints.values() if j.kind == "prismatic"}


def tcp_data() -> dict:
    """The tcp frame exactly as :mod:`tamp.geometry.robot` builds it: a fixed offset from its parent link."""
    return {"name": "tcp", "parent_link": TCP_LINK, "parent_to_tcp": [0.0, 0.0, TCP_OFFSET, 0.0, 0.0, 0.0, 1.0]}


def _segment_grasp(v: VerifiedStep, segment: Segment) -> Grasp | None:
    """The grasp of the body held in ``segment``: the step's grasp before it, else the one it makes (pick)."""
    if segment.held is None:
        return None
    for scene in (v.scene_before, v.scene_after):
        if scene.held is not None and scene.held.body == segment.held:
            return scene.held
    raise ValueError(f"{v.step}: segment {segment.kind} holds {segment.held}, but no scene of the step has its grasp")


def contact_data(robot: RobotModel, v: VerifiedStep, segment: Segment, path: np.ndarray) -> dict | None:
    """How the pushed body moves: the verifier's model is a translation with the tcp in the table plane.

    The body keeps its height and orientation and follows the tcp's xy displacement from
    the segment's first waypoint; its pose is recorded at every waypoint.
    """
    if segment.pushed is None:
        return None
    start = v.scene_before.body(segment.pushed).pose
    tcp = robot.tcp_batch(path)[:, :3, 3]
    offset = np.asarray(start.position) - tcp[0]
    poses = []
    for position in tcp:
        x, y = np.asarray(start.position[:2]) + (position[:2] - tcp[0][:2])
        poses.append(Pose((float(x), float(y), start.position[2]), start.quat).to_list())
    return {
        "body": segment.pushed,
        "tool": segment.held,
        "motion": "translate-xy-with-tcp",
        "tcp_to_body_offset": offset.tolist(),
        "poses": poses,
    }


def segment_data(robot: RobotModel, v: VerifiedStep, segment: Segment, fingers: list[float]) -> dict:
    path = np.asarray(segment.path, dtype=float).round(WAYPOINT_DECIMALS)
    grasp = _segment_grasp(v, segment)
    return {
        "kind": segment.kind,
        "held": segment.held,
        "grasp": None if grasp is None else grasp.hand_to_object.to_list(),
        "pushed": segment.pushed,
        "contact": contact_data(robot, v, segment, path),
        "fingers": list(fingers),
        "waypoints": path.tolist(),
    }


def replay_data(ctx: GeometryContext, verification: Verification) -> dict:
    """The ``geometry`` section of the plan JSON for a verified plan."""
    robot = ctx.scene.robot
    urdf = file_ref(robot.urdf, in_data=True)
    fingers = finger_joints(ctx.robot)
    values = list(fingers.values())
    steps = []
    for index, v in enumerate(verification.steps):
        steps.append(
            {
                "index": index,
                "step": str(v.step),
                "skill": v.step.skill,
                "args": list(v.step.args),
                "params": to_json(v.params),
                "scene": scene_data(v.scene_before, values),
                "segments": [segment_data(ctx.robot, v, s, values) for s in v.segments],
            }
        )
    final = verification.steps[-1].scene_after if verification.steps else ctx.scene
    return {
        "robot": {
            "urdf": urdf["path"],
            "urdf_root": urdf["root"],
            "urdf_sha256": _sha256(ctx.robot.urdf),
            "pybullet_version": metadata.version("pybullet"),
            "base": robot.base.to_list(),
        },
        "joint_names": list(ctx.robot.arm_joints),
        "finger_joint_names": list(fingers),
        "tcp": tcp_data(),
        "frames": {
            "pose": "x y z qx qy qz qw: position (m) and unit quaternion (scalar last), in the world frame",
            "hand_to_object": "the object's pose in the tcp frame (see tcp)",
        },
        "steps": steps,
        "final_scene": scene_data(final, values),
        "options": asdict(ctx.options),
    }


# ---------------------------------------------------------------------- reading it back


def shape_from_data(data: dict, problem_dir: Path | None = None) -> Shape:
    kind = data["type"]
    if kind == "box":
        return Box(tuple(data["size"]))
    if kind == "cylinder":
        return Cylinder(data["radius"], data["height"])
    if kind == "sphere":
        return Sphere(data["radius"])
    if kind == "mesh":
        return Mesh(resolve_ref(data, problem_dir), data["scale"])
    if kind == "compound":
        parts = tuple((shape_from_data(p["shape"], problem_dir), pose_from_list(p["pose"])) for p in data["parts"])
        return Compound(parts)
    raise ValueError(f"unknown shape type {kind!r}")


def pose_from_list(values: list[float]) -> Pose:
    return Pose(tuple(values[:3]), tuple(values[3:]))


def scene_from_data(data: dict, robot: dict, problem_dir: Path | None = None) -> Scene:
    """The :class:`Scene` that :func:`scene_data` wrote (with the plan's ``robot`` entry)."""
    bodies = {
        b["name"]: Body(b["name"], shape_from_data(b["shape"], problem_dir), pose_from_list(b["pose"]), b["movable"],
                        tuple(b["color"]))  # fmt: skip
        for b in data["bodies"]
    }
    held = data["held"]
    grasp = None if held is None else Grasp(held["body"], pose_from_list(held["hand_to_object"]))
    # tamp looks a relative URDF name up in pybullet_data itself: keep it as written there.
    ref = {"path": robot["urdf"], "root": robot["urdf_root"]}
    urdf = ref["path"] if ref["root"] == PYBULLET_DATA else resolve_ref(ref, problem_dir)
    return Scene(Robot(urdf, pose_from_list(robot["base"]), tuple(data["q"])), bodies, grasp)
