"""Replay a verified plan in PyBullet: drive the arm along every segment, carry held bodies.

``replay`` yields the world at each waypoint so callers can check contacts (tests) or
take pictures (rendering). Only the plan's replay data is used, not the planner's state.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Iterator

import numpy as np

from tamp.geometry.transforms import Pose
from tamp.sim.world import PyBulletWorld
from tamp.verify.replay import pose_from_list

TCP_OFFSET = 0.1034  # panda_hand to the tool-centre point, along the hand's z axis


def tcp_pose(world: PyBulletWorld) -> np.ndarray:
    offset = np.eye(4)
    offset[2, 3] = TCP_OFFSET
    return world.link_pose("panda_hand") @ offset


@dataclass
class Frame:
    step: int  # 0-based step index
    segment: int  # index of the segment in the step
    kind: str
    index: int  # waypoint index in the segment
    last: bool  # last waypoint of the segment


def replay(world: PyBulletWorld, geometry: dict) -> Iterator[Frame]:
    """Move ``world`` through every waypoint of ``geometry`` (``Plan.geometry``)."""
    for number, step in enumerate(geometry["steps"]):
        for body in step["scene"]["bodies"]:
            world.set_pose(body["name"], pose_from_list(body["pose"]))
        for index, segment in enumerate(step["segments"]):
            grasp = None
            if segment["held"] is not None:
                grasp = pose_from_list(_grasp_of(geometry, number, segment["held"]))
            pushed_offset = None
            path = segment["waypoints"]
            for i, q in enumerate(path):
                world.set_q(q)
                tcp = tcp_pose(world)
                if grasp is not None:
                    world.set_pose(segment["held"], Pose.from_matrix(tcp @ grasp.matrix()))
                if segment["pushed"] is not None:
                    if pushed_offset is None:
                        start = pose_from_list(next(b["pose"] for b in step["scene"]["bodies"] if b["name"] == segment["pushed"]))
                        pushed_offset = start.matrix()[:3, 3] - tcp[:3, 3]
                        pushed_quat = start.quat
                    position = tcp[:3, 3] + pushed_offset
                    world.set_pose(segment["pushed"], Pose(tuple(position), pushed_quat))
                yield Frame(number, index, segment["kind"], i, i == len(path) - 1)


def _grasp_of(geometry: dict, step: int, body: str) -> list[float]:
    """The grasp transform of ``body``: from the first scene, from this step on, where it is held."""
    for later in [*geometry["steps"][step:], {"scene": geometry["final_scene"]}]:
        held = later["scene"]["held"]
        if held is not None and held["body"] == body:
            return held["hand_to_object"]
    raise KeyError(f"no grasp recorded for {body}")
