"""Replay a verified plan in PyBullet: drive the arm along every segment, carry held bodies.

``replay`` yields the world at each waypoint so callers can check contacts (tests) or
take pictures (rendering). Only the plan's replay data is used, not the planner's state.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Iterator

import numpy as np
from tamp.sim.bullet import pybullet as p

from tamp.geometry.transforms import Pose
from tamp.sim.world import PyBulletWorld
from tamp.verify.replay import pose_from_list


def tcp_pose(world: PyBulletWorld, tcp: dict) -> np.ndarray:
    """The world transform of the plan's tcp frame (``geometry["tcp"]``: a parent link and an offset)."""
    return world.link_pose(tcp["parent_link"]) @ pose_from_list(tcp["parent_to_tcp"]).matrix()


def set_fingers(world: PyBulletWorld, names: list[str], values: list[float]) -> None:
    index = {p.getJointInfo(world.robot, j, physicsClientId=world.client)[1].decode(): j for j in world.fingers}
    for name, value in zip(names, values):
        p.resetJointState(world.robot, index[name], float(value), physicsClientId=world.client)


@dataclass
class Frame:
    step: int  # 0-based step index
    segment: int  # index of the segment in the step
    kind: str
    index: int  # waypoint index in the segment
    last: bool  # last waypoint of the segment


def replay(world: PyBulletWorld, geometry: dict) -> Iterator[Frame]:
    """Move ``world`` through every waypoint of ``geometry`` (``Plan.geometry``).

    A held body follows the tcp by the segment's grasp; a pushed body takes the pose
    recorded for each waypoint (``contact.poses``).
    """
    for number, step in enumerate(geometry["steps"]):
        for body in step["scene"]["bodies"]:
            world.set_pose(body["name"], pose_from_list(body["pose"]))
        for index, segment in enumerate(step["segments"]):
            set_fingers(world, geometry["finger_joint_names"], segment["fingers"])
            grasp = None if segment["grasp"] is None else pose_from_list(segment["grasp"]).matrix()
            contact = segment["contact"]
            path = segment["waypoints"]
            for i, q in enumerate(path):
                world.set_q(q)
                if grasp is not None:
                    world.set_pose(segment["held"], Pose.from_matrix(tcp_pose(world, geometry["tcp"]) @ grasp))
                if contact is not None:
                    world.set_pose(contact["body"], pose_from_list(contact["poses"][i]))
                yield Frame(number, index, segment["kind"], i, i == len(path) - 1)
