"""Replay data: a verified plan as plain JSON, readable without tamp's code.

For every step: the scene at its start (each body's shape and pose), the held object
and its grasp transform, and the joint waypoints of every motion segment.
"""

from __future__ import annotations

from dataclasses import asdict

from tamp.geometry.scene import Body, Box, Compound, Cylinder, Grasp, Mesh, Robot, Scene, Shape, Sphere
from tamp.geometry.transforms import Pose
from tamp.verify.context import GeometryContext
from tamp.verify.verifier import Verification


def shape_data(shape: Shape) -> dict:
    if isinstance(shape, Box):
        return {"type": "box", "size": list(shape.size)}
    if isinstance(shape, Cylinder):
        return {"type": "cylinder", "radius": shape.radius, "height": shape.height}
    if isinstance(shape, Sphere):
        return {"type": "sphere", "radius": shape.radius}
    if isinstance(shape, Mesh):
        return {"type": "mesh", "path": shape.path, "scale": shape.scale}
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


def scene_data(scene: Scene) -> dict:
    return {
        "q": list(scene.robot.q),
        "bodies": [body_data(b) for b in scene.bodies.values()],
        "held": None if scene.held is None else {"body": scene.held.body, "hand_to_object": scene.held.hand_to_object.to_list()},
    }


def replay_data(ctx: GeometryContext, verification: Verification) -> dict:
    robot = ctx.scene.robot
    steps = []
    for v in verification.steps:
        steps.append(
            {
                "step": str(v.step),
                "params": {k: (val.to_list() if hasattr(val, "to_list") else val) for k, val in v.params.items()},
                "scene": scene_data(v.scene_before),
                "segments": [
                    {"kind": s.kind, "held": s.held, "pushed": s.pushed, "waypoints": s.path.round(6).tolist()}
                    for s in v.segments
                ],
            }
        )
    final = verification.steps[-1].scene_after if verification.steps else ctx.scene
    return {
        "robot": {"urdf": robot.urdf, "urdf_source": "pybullet_data", "base": robot.base.to_list()},
        "joint_names": list(ctx.robot.arm_joints),
        "frames": {"hand": "tcp: panda_hand translated 0.1034 m along its z axis", "pose": "x y z qx qy qz qw"},
        "steps": steps,
        "final_scene": scene_data(final),
        "options": asdict(ctx.options),
    }


# ---------------------------------------------------------------------- reading it back


def shape_from_data(data: dict) -> Shape:
    kind = data["type"]
    if kind == "box":
        return Box(tuple(data["size"]))
    if kind == "cylinder":
        return Cylinder(data["radius"], data["height"])
    if kind == "sphere":
        return Sphere(data["radius"])
    if kind == "mesh":
        return Mesh(data["path"], data["scale"])
    if kind == "compound":
        return Compound(tuple((shape_from_data(p["shape"]), pose_from_list(p["pose"])) for p in data["parts"]))
    raise ValueError(f"unknown shape type {kind!r}")


def pose_from_list(values: list[float]) -> Pose:
    return Pose(tuple(values[:3]), tuple(values[3:]))


def scene_from_data(data: dict, robot: dict) -> Scene:
    """The :class:`Scene` that :func:`scene_data` wrote (with the plan's ``robot`` entry)."""
    bodies = {
        b["name"]: Body(b["name"], shape_from_data(b["shape"]), pose_from_list(b["pose"]), b["movable"], tuple(b["color"]))
        for b in data["bodies"]
    }
    held = data["held"]
    grasp = None if held is None else Grasp(held["body"], pose_from_list(held["hand_to_object"]))
    return Scene(Robot(robot["urdf"], pose_from_list(robot["base"]), tuple(data["q"])), bodies, grasp)
