"""Replay data: a verified plan as plain JSON, readable without tamp's code.

For every step: the scene at its start (each body's shape and pose), the held object
and its grasp transform, and the joint waypoints of every motion segment.
"""

from __future__ import annotations

from dataclasses import asdict

from tamp.geometry.scene import Body, Box, Compound, Cylinder, Mesh, Scene, Shape, Sphere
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
