"""Replay a tamp plan JSON in PyBullet using nothing of tamp: only the file, pybullet and pybullet_data.

This is the proof that the plan JSON is self-contained (tests/test_plan_json.py runs it
with tamp made unimportable). It loads the robot's URDF, builds every body from its
recorded shape, drives the arm and fingers through every waypoint, carries a held body
by the segment's grasp, moves a pushed body to its recorded poses, and reports each
penetration deeper than a tolerance and each final pose that differs from ``final_scene``.

    python tests/plan_replayer.py PLAN.json [PLAN.json ...]   # exit 1 on any finding
"""

from __future__ import annotations

import argparse
import json
import math
import sys
from dataclasses import dataclass, field
from pathlib import Path

import pybullet as p
import pybullet_data

# PyBullet's contact margins make touching bodies read as up to ~1 mm deep (the same
# tolerance as tests/geometry/test_tamp.py).
PENETRATION_TOLERANCE = 2e-3  # m
POSITION_TOLERANCE = 1e-3  # m, replayed vs recorded final body positions
ANGLE_TOLERANCE = 1e-2  # rad
JOINT_TOLERANCE = 1e-6  # rad: the final waypoint is the final scene's q

Pose = tuple[tuple[float, float, float], tuple[float, float, float, float]]


@dataclass
class Report:
    """What one replay found: penetrations, final-pose mismatches, and how much was replayed."""

    file: str
    waypoints: int = 0
    penetrations: list[str] = field(default_factory=list)
    mismatches: list[str] = field(default_factory=list)
    final_poses: dict[str, list[float]] = field(default_factory=dict)

    @property
    def ok(self) -> bool:
        return not self.penetrations and not self.mismatches


def split(pose: list[float]) -> Pose:
    return (tuple(pose[:3]), tuple(pose[3:]))


def compose(a: Pose, b: Pose) -> Pose:
    position, orientation = p.multiplyTransforms(a[0], a[1], b[0], b[1])
    return (tuple(position), tuple(orientation))


def resolve(path: str, root: str | None, problem_dir: Path) -> str:
    if root == "pybullet_data":
        return str(Path(pybullet_data.getDataPath()) / path)
    if root == "problem":
        return str(problem_dir / path)
    return path


class Replayer:
    """One PyBullet client (DIRECT) holding the plan's robot and bodies."""

    def __init__(self, geometry: dict, problem_dir: Path) -> None:
        self.geometry = geometry
        self.problem_dir = problem_dir
        self.client = p.connect(p.DIRECT)
        robot = geometry["robot"]
        base = split(robot["base"])
        urdf = resolve(robot["urdf"], robot["urdf_root"], problem_dir)
        self.robot = p.loadURDF(urdf, base[0], base[1], useFixedBase=True, physicsClientId=self.client)
        info = [p.getJointInfo(self.robot, j, physicsClientId=self.client) for j in range(self._num_joints())]
        self.joint_index = {i[1].decode(): i[0] for i in info}
        self.link_index = {i[12].decode(): i[0] for i in info}
        self.link_index[p.getBodyInfo(self.robot, physicsClientId=self.client)[0].decode()] = -1
        self.link_name = {index: name for name, index in self.link_index.items()}
        parent = {i[0]: i[16] for i in info}
        tcp_link = self.link_index[geometry["tcp"]["parent_link"]]
        # The links that move with the tcp's parent (hand and fingers) may touch what they hold.
        self.gripper = {j for j in parent if self._descends(j, tcp_link, parent)}
        first = geometry["steps"][0]["scene"] if geometry["steps"] else geometry["final_scene"]
        self.bodies = {b["name"]: self._body(b) for b in first["bodies"]}
        self.set_robot(first["q"], first["fingers"])
        # Bodies the robot's base stands on or in (the table) are not collisions of the base.
        self.mounted = {n for n, b in self.bodies.items() if self._depth(self.robot, b, -1) < -PENETRATION_TOLERANCE}

    def close(self) -> None:
        p.disconnect(self.client)

    def _num_joints(self) -> int:
        return p.getNumJoints(self.robot, physicsClientId=self.client)

    @staticmethod
    def _descends(link: int, ancestor: int, parent: dict[int, int]) -> bool:
        while link != -1:
            if link == ancestor:
                return True
            link = parent[link]
        return ancestor == -1

    # -- building ---------------------------------------------------------------------
    def _shapes(self, shape: dict, local: Pose) -> list[int]:
        kw = {"collisionFramePosition": local[0], "collisionFrameOrientation": local[1], "physicsClientId": self.client}
        kind = shape["type"]
        if kind == "box":
            return [p.createCollisionShape(p.GEOM_BOX, halfExtents=[s / 2 for s in shape["size"]], **kw)]
        if kind == "cylinder":
            return [p.createCollisionShape(p.GEOM_CYLINDER, radius=shape["radius"], height=shape["height"], **kw)]
        if kind == "sphere":
            return [p.createCollisionShape(p.GEOM_SPHERE, radius=shape["radius"], **kw)]
        if kind == "mesh":
            path = resolve(shape["path"], shape["root"], self.problem_dir)
            return [p.createCollisionShape(p.GEOM_MESH, fileName=path, meshScale=[shape["scale"]] * 3, **kw)]
        if kind == "compound":
            return [c for part in shape["parts"] for c in self._shapes(part["shape"], compose(local, split(part["pose"])))]
        raise ValueError(f"unknown shape type {kind!r}")

    def _body(self, body: dict) -> int:
        shapes = self._shapes(body["shape"], ((0.0, 0.0, 0.0), (0.0, 0.0, 0.0, 1.0)))
        position, orientation = split(body["pose"])
        n = len(shapes) - 1
        # Parts after the first become fixed child links at the body origin (their offsets are in the shapes).
        return p.createMultiBody(
            0, shapes[0], -1, position, orientation,
            linkMasses=[0] * n, linkCollisionShapeIndices=shapes[1:], linkVisualShapeIndices=[-1] * n,
            linkPositions=[(0, 0, 0)] * n, linkOrientations=[(0, 0, 0, 1)] * n,
            linkInertialFramePositions=[(0, 0, 0)] * n, linkInertialFrameOrientations=[(0, 0, 0, 1)] * n,
            linkParentIndices=[0] * n, linkJointTypes=[p.JOINT_FIXED] * n, linkJointAxis=[(0, 0, 1)] * n,
            physicsClientId=self.client,
        )  # fmt: skip

    # -- state ------------------------------------------------------------------------
    def set_robot(self, q: list[float], fingers: list[float]) -> None:
        for name, value in zip(self.geometry["joint_names"], q):
            p.resetJointState(self.robot, self.joint_index[name], value, physicsClientId=self.client)
        for name, value in zip(self.geometry["finger_joint_names"], fingers):
            p.resetJointState(self.robot, self.joint_index[name], value, physicsClientId=self.client)

    def set_pose(self, name: str, pose: Pose) -> None:
        p.resetBasePositionAndOrientation(self.bodies[name], pose[0], pose[1], physicsClientId=self.client)

    def pose(self, name: str) -> Pose:
        position, orientation = p.getBasePositionAndOrientation(self.bodies[name], physicsClientId=self.client)
        return (tuple(position), tuple(orientation))

    def tcp(self) -> Pose:
        tcp = self.geometry["tcp"]
        state = p.getLinkState(self.robot, self.link_index[tcp["parent_link"]], computeForwardKinematics=True,
                               physicsClientId=self.client)  # fmt: skip
        return compose((tuple(state[4]), tuple(state[5])), split(tcp["parent_to_tcp"]))

    def _depth(self, a: int, b: int, link_a: int | None = None) -> float:
        kw = {"physicsClientId": self.client}
        if link_a is not None:
            kw["linkIndexA"] = link_a
        return min((pt[8] for pt in p.getClosestPoints(a, b, 0.0, **kw)), default=math.inf)

    # -- replay -----------------------------------------------------------------------
    def penetrations(self, held: str | None, pushed: str | None) -> list[str]:
        found = []
        for name, body in self.bodies.items():
            for link, link_name in self.link_name.items():
                if (name == held and link in self.gripper) or (link == -1 and name in self.mounted):
                    continue
                if self._depth(self.robot, body, link) < -PENETRATION_TOLERANCE:
                    found.append(f"{link_name} with {name}")
            for mover in (held, pushed):
                if mover is not None and name not in (held, pushed):
                    if self._depth(self.bodies[mover], body) < -PENETRATION_TOLERANCE:
                        found.append(f"{mover} with {name}")
        return found

    def run(self, report: Report) -> None:
        for step in self.geometry["steps"]:
            for body in step["scene"]["bodies"]:
                self.set_pose(body["name"], split(body["pose"]))
            for segment in step["segments"]:
                grasp = None if segment["grasp"] is None else split(segment["grasp"])
                contact = segment["contact"]
                for i, q in enumerate(segment["waypoints"]):
                    self.set_robot(q, segment["fingers"])
                    if grasp is not None:
                        self.set_pose(segment["held"], compose(self.tcp(), grasp))
                    if contact is not None:
                        self.set_pose(contact["body"], split(contact["poses"][i]))
                    report.waypoints += 1
                    where = f"step {step['index'] + 1} {step['step']} {segment['kind']} waypoint {i}"
                    report.penetrations += [f"{where}: {f}" for f in self.penetrations(segment["held"], segment["pushed"])]
        self._compare_final(report)

    def _compare_final(self, report: Report) -> None:
        final = self.geometry["final_scene"]
        for body in final["bodies"]:
            (position, orientation), (want_position, want_orientation) = self.pose(body["name"]), split(body["pose"])
            report.final_poses[body["name"]] = [*position, *orientation]
            distance = math.dist(position, want_position)
            dot = min(1.0, abs(sum(a * b for a, b in zip(orientation, want_orientation))))
            angle = 2 * math.acos(dot)
            if distance > POSITION_TOLERANCE or angle > ANGLE_TOLERANCE:
                report.mismatches.append(f"{body['name']} ends {distance:.2e} m, {angle:.2e} rad from final_scene")
        names = self.geometry["joint_names"]
        q = [p.getJointState(self.robot, self.joint_index[n], physicsClientId=self.client)[0] for n in names]
        if any(abs(a - b) > JOINT_TOLERANCE for a, b in zip(q, final["q"])):
            report.mismatches.append("the arm does not end at final_scene's q")


def replay_file(path: str | Path, problem_dir: Path | None = None) -> Report:
    """Replay one plan JSON; ``problem_dir`` (default: beside the recorded problem file) anchors root ``problem``."""
    document = json.loads(Path(path).read_text())
    report = Report(str(path))
    if document["geometry"] is None:
        return report
    if problem_dir is None:
        problem_dir = Path(document["problem"]["file"] or ".").parent
    replayer = Replayer(document["geometry"], problem_dir)
    try:
        replayer.run(report)
    finally:
        replayer.close()
    return report


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("plans", nargs="+", metavar="PLAN.json")
    parser.add_argument("--problem-dir", type=Path, help="where files with root 'problem' are (default: beside problem.file)")
    args = parser.parse_args(argv)
    reports = [replay_file(plan, args.problem_dir) for plan in args.plans]
    json.dump([{**vars(r), "ok": r.ok} for r in reports], sys.stdout, indent=1)
    print()
    return 0 if all(r.ok for r in reports) else 1


if __name__ == "__main__":
    sys.exit(main())
