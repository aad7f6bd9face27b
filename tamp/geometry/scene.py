"""The geometric state: a robot, fixed bodies and movable objects with shapes and poses.

A :class:`Scene` is a value: skills' effect models return a new scene rather than
mutating one, so a plan's scene at every step can be kept, compared and replayed.
"""

from __future__ import annotations

from dataclasses import dataclass, field, replace
from typing import Union

import numpy as np

from tamp.geometry.transforms import Pose

PANDA_URDF = "franka_panda/panda.urdf"  # in pybullet_data
PANDA_HOME = (0.0, -0.785, 0.0, -2.356, 0.0, 1.571, 0.785)


# ---------------------------------------------------------------------- shapes


@dataclass(frozen=True)
class Box:
    size: tuple[float, float, float]  # full extents along x, y, z (m)


@dataclass(frozen=True)
class Cylinder:
    radius: float
    height: float  # along the local z axis


@dataclass(frozen=True)
class Sphere:
    radius: float


@dataclass(frozen=True)
class Mesh:
    path: str  # a file trimesh can load (.obj, .stl, ...), relative paths from the problem file
    scale: float = 1.0


@dataclass(frozen=True)
class Compound:
    """Several primitives rigidly joined, each at a pose in the body frame (e.g. an L-shaped hook)."""

    parts: tuple[tuple["Shape", Pose], ...]


Shape = Union[Box, Cylinder, Sphere, Mesh, Compound]


# ---------------------------------------------------------------------- bodies


@dataclass(frozen=True)
class Body:
    """A named rigid body. Fixed bodies (table, rack) never move; movable ones can be grasped."""

    name: str
    shape: Shape
    pose: Pose
    movable: bool = True
    color: tuple[float, float, float, float] = (0.7, 0.7, 0.7, 1.0)

    def moved(self, pose: Pose) -> "Body":
        return replace(self, pose=pose)


@dataclass(frozen=True)
class Robot:
    """The arm: a URDF (from pybullet_data unless absolute), its base pose and joint values."""

    urdf: str = PANDA_URDF
    base: Pose = Pose()
    q: tuple[float, ...] = PANDA_HOME


@dataclass(frozen=True)
class Grasp:
    """An object held by the hand: ``hand_to_object`` is the object's pose in the hand frame."""

    body: str
    hand_to_object: Pose


@dataclass(frozen=True)
class Scene:
    """Robot, bodies by name, and the held object (if any)."""

    robot: Robot = field(default_factory=Robot)
    bodies: dict[str, Body] = field(default_factory=dict)
    held: Grasp | None = None

    def __hash__(self) -> int:  # bodies is a dict; scenes are compared by value
        return hash((self.robot, tuple(sorted(self.bodies.items())), self.held))

    def body(self, name: str) -> Body:
        return self.bodies[name]

    def movable(self) -> list[str]:
        return [n for n, b in self.bodies.items() if b.movable]

    def fixed(self) -> list[str]:
        return [n for n, b in self.bodies.items() if not b.movable]

    def with_pose(self, name: str, pose: Pose) -> "Scene":
        bodies = dict(self.bodies)
        bodies[name] = bodies[name].moved(pose)
        return replace(self, bodies=bodies)

    def with_q(self, q) -> "Scene":
        return replace(self, robot=replace(self.robot, q=tuple(float(v) for v in q)))

    def grasping(self, grasp: Grasp | None) -> "Scene":
        return replace(self, held=grasp)

    def position(self, name: str) -> np.ndarray:
        return np.array(self.bodies[name].pose.position)
