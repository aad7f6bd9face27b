"""``inworkspace``: whether the arm can plausibly reach a body.

This is an approximation for the symbolic state, a ring sector around the robot base;
inverse kinematics during geometric verification is the real test.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from tamp.geometry.classifiers import register_predicate
from tamp.geometry.surfaces import body, centre_xy
from tamp.geometry.scene import Scene


@dataclass(frozen=True)
class Workspace:
    """A ring sector in the robot base frame: planar distance and bearing limits."""

    min_radius: float = 0.25  # closer than this the arm folds into itself (m)
    max_radius: float = 0.75  # about the Panda's comfortable reach over a table (m)
    max_bearing: float = 2.0  # |angle| from the base's x axis (rad); behind the base is out


WORKSPACE = Workspace()


def planar_polar(scene: Scene, a: str) -> tuple[float, float]:
    """(distance, bearing) of a body's xy centre in the robot base frame."""
    centre = centre_xy(body(scene, a))
    base = scene.robot.base
    offset = np.array([centre[0], centre[1], base.position[2]]) - np.array(base.position)
    local = base.matrix()[:3, :3].T @ offset
    return float(math.hypot(local[0], local[1])), float(math.atan2(local[1], local[0]))


@register_predicate("inworkspace")
def inworkspace(scene: Scene, a: str) -> bool:
    """``a``'s centre lies within :data:`WORKSPACE` of the robot base."""
    distance, bearing = planar_polar(scene, a)
    return WORKSPACE.min_radius <= distance <= WORKSPACE.max_radius and abs(bearing) <= WORKSPACE.max_bearing
