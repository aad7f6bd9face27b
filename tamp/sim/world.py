"""A :class:`~tamp.geometry.scene.Scene` as a PyBullet world (DIRECT mode, no GUI).

Used to replay and check trajectories with PyBullet's own contact queries (a backend
independent of tamp's FCL checker) and to render key frames.
"""

from __future__ import annotations

import os
from pathlib import Path

import numpy as np
from tamp.sim.bullet import pybullet as p
import pybullet_data

from tamp.geometry.scene import Body, Box, Compound, Cylinder, Mesh, Scene, Sphere
from tamp.geometry.transforms import Pose

FINGER_OPENING = 0.04


class PyBulletWorld:
    """One private PyBullet client holding the robot and every body of a scene."""

    def __init__(self, scene: Scene) -> None:
        self.client = p.connect(p.DIRECT)
        p.setAdditionalSearchPath(pybullet_data.getDataPath(), physicsClientId=self.client)
        urdf = scene.robot.urdf
        path = urdf if os.path.isabs(urdf) else str(Path(pybullet_data.getDataPath()) / urdf)
        base = scene.robot.base
        self.robot = p.loadURDF(path, base.position, base.quat, useFixedBase=True, physicsClientId=self.client)
        self.joints = [j for j in range(p.getNumJoints(self.robot, physicsClientId=self.client))
                       if p.getJointInfo(self.robot, j, physicsClientId=self.client)[2] == p.JOINT_REVOLUTE]  # fmt: skip
        self.fingers = [j for j in range(p.getNumJoints(self.robot, physicsClientId=self.client))
                        if p.getJointInfo(self.robot, j, physicsClientId=self.client)[2] == p.JOINT_PRISMATIC]  # fmt: skip
        self.links = {p.getJointInfo(self.robot, j, physicsClientId=self.client)[12].decode(): j
                      for j in range(p.getNumJoints(self.robot, physicsClientId=self.client))}  # fmt: skip
        self.bodies = {name: self._add(body) for name, body in scene.bodies.items()}
        for j in self.fingers:
            p.resetJointState(self.robot, j, FINGER_OPENING, physicsClientId=self.client)
        self.set_q(scene.robot.q)

    def close(self) -> None:
        if self.client is not None and p.isConnected(self.client):
            p.disconnect(self.client)
        self.client = None

    def __enter__(self) -> "PyBulletWorld":
        return self

    def __exit__(self, *exc) -> None:
        self.close()

    # -- building -------------------------------------------------------------
    def _shape(self, shape, local: Pose, color) -> tuple[list, list]:
        kw = {"physicsClientId": self.client}
        if isinstance(shape, Box):
            half = [s / 2 for s in shape.size]
            col = p.createCollisionShape(p.GEOM_BOX, halfExtents=half, collisionFramePosition=local.position,
                                         collisionFrameOrientation=local.quat, **kw)  # fmt: skip
            vis = p.createVisualShape(p.GEOM_BOX, halfExtents=half, rgbaColor=color, visualFramePosition=local.position,
                                      visualFrameOrientation=local.quat, **kw)  # fmt: skip
        elif isinstance(shape, Cylinder):
            col = p.createCollisionShape(p.GEOM_CYLINDER, radius=shape.radius, height=shape.height,
                                         collisionFramePosition=local.position, collisionFrameOrientation=local.quat, **kw)  # fmt: skip
            vis = p.createVisualShape(p.GEOM_CYLINDER, radius=shape.radius, length=shape.height, rgbaColor=color,
                                      visualFramePosition=local.position, visualFrameOrientation=local.quat, **kw)  # fmt: skip
        elif isinstance(shape, Sphere):
            col = p.createCollisionShape(p.GEOM_SPHERE, radius=shape.radius, collisionFramePosition=local.position, **kw)
            vis = p.createVisualShape(p.GEOM_SPHERE, radius=shape.radius, rgbaColor=color,
                                      visualFramePosition=local.position, **kw)  # fmt: skip
        elif isinstance(shape, Mesh):
            scale = [shape.scale] * 3
            col = p.createCollisionShape(p.GEOM_MESH, fileName=shape.path, meshScale=scale,
                                         collisionFramePosition=local.position, collisionFrameOrientation=local.quat, **kw)  # fmt: skip
            vis = p.createVisualShape(p.GEOM_MESH, fileName=shape.path, meshScale=scale, rgbaColor=color,
                                      visualFramePosition=local.position, visualFrameOrientation=local.quat, **kw)  # fmt: skip
        elif isinstance(shape, Compound):
            cols, viss = [], []
            for part, pose in shape.parts:
                c, v = self._shape(part, local @ pose, color)
                cols += c
                viss += v
            return cols, viss
        else:
            raise TypeError(f"not a shape: {shape!r}")
        return [col], [vis]

    def _add(self, body: Body) -> int:
        cols, viss = self._shape(body.shape, Pose(), list(body.color))
        kw = {"physicsClientId": self.client}
        if len(cols) == 1:
            return p.createMultiBody(0, cols[0], viss[0], body.pose.position, body.pose.quat, **kw)
        # A compound: one base link per part is not possible, so parts become fixed child links.
        n = len(cols) - 1
        return p.createMultiBody(
            0, cols[0], viss[0], body.pose.position, body.pose.quat,
            linkMasses=[0] * n, linkCollisionShapeIndices=cols[1:], linkVisualShapeIndices=viss[1:],
            linkPositions=[(0, 0, 0)] * n, linkOrientations=[(0, 0, 0, 1)] * n,
            linkInertialFramePositions=[(0, 0, 0)] * n, linkInertialFrameOrientations=[(0, 0, 0, 1)] * n,
            linkParentIndices=[0] * n, linkJointTypes=[p.JOINT_FIXED] * n, linkJointAxis=[(0, 0, 1)] * n, **kw,
        )  # fmt: skip

    # -- state ----------------------------------------------------------------
    def set_q(self, q) -> None:
        for j, value in zip(self.joints, q):
            p.resetJointState(self.robot, j, float(value), physicsClientId=self.client)

    def set_pose(self, name: str, pose: Pose) -> None:
        p.resetBasePositionAndOrientation(self.bodies[name], pose.position, pose.quat, physicsClientId=self.client)

    def pose_all(self, q, fingers, poses: dict) -> None:
        """The arm at ``q``, the fingers at ``fingers`` and each body at its (position, quaternion)."""
        self.set_q(q)
        for j, value in zip(self.fingers, fingers):
            p.resetJointState(self.robot, j, float(value), physicsClientId=self.client)
        for name, (position, quat) in poses.items():
            p.resetBasePositionAndOrientation(self.bodies[name], position, quat, physicsClientId=self.client)

    def set_scene(self, scene: Scene) -> None:
        self.set_q(scene.robot.q)
        for name, body in scene.bodies.items():
            self.set_pose(name, body.pose)

    def link_pose(self, link: str) -> np.ndarray:
        state = p.getLinkState(self.robot, self.links[link], computeForwardKinematics=True, physicsClientId=self.client)
        return Pose(tuple(state[4]), tuple(state[5])).matrix()

    # -- queries --------------------------------------------------------------
    def contacts(self, a: int, b: int, margin: float = 0.0) -> list:
        return p.getClosestPoints(a, b, distance=margin, physicsClientId=self.client)

    def penetrating(self, a: int, b: int, tolerance: float = 1e-3, link_a: int | None = None) -> bool:
        kw = {"physicsClientId": self.client}
        if link_a is None:
            points = p.getClosestPoints(a, b, distance=0.0, **kw)
        else:
            points = p.getClosestPoints(a, b, distance=0.0, linkIndexA=link_a, **kw)
        return any(pt[8] < -tolerance for pt in points)
