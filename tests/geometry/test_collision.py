"""Collision checking with real FCL, cross-checked against real PyBullet.

The agreement test builds its own PyBullet world (not the benchmark's checker): environment
pairs from ``performCollisionDetection`` + ``getContactPoints``, self pairs from
``getClosestPoints(distance=0)``. Both checkers see the same solids: PyBullet's convex hulls of
the ``.obj`` collision meshes swept by its 1 mm margin, and ours built with
``padding=PYBULLET_MARGIN``; PyBullet's boxes get a zero margin (it would round their edges).
PyBullet's distances are good to ~2e-5 m, so a pair whose status flips when our padding moves
by +-50 um is a numerical tie, not a mismatch.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pybullet as p
import pytest

from tamp.geometry.collision import PYBULLET_MARGIN, CollisionWorld, Contact
from tamp.geometry.ik import solve_ik
from tamp.geometry.robot import FINGER_OPENING
from tamp.geometry.urdf import resolve_urdf
from tamp.geometry.scene import PANDA_HOME, Body, Box, Compound, Grasp, Scene
from tamp.geometry.shapes import body_objects
from tamp.geometry.transforms import Pose

TIE_BAND = 5e-5  # m
FOLDED = (0.0, 0.0, 0.0, -3.07, 0.0, 0.0, 0.0)  # elbow folded shut: the hand lands on the upper arm
DOWN = np.diag([1.0, -1.0, -1.0, 1.0])  # tcp orientation with the gripper pointing down


class BulletContacts:
    """An independent PyBullet contact checker over named pairs (see the module docstring)."""

    def __init__(self, scene: Scene, pairs: list[tuple[str, str]]) -> None:
        self.client = c = p.connect(p.DIRECT)
        self.robot = p.loadURDF(resolve_urdf(scene.robot.urdf), useFixedBase=True, physicsClientId=c)
        self.link = {"panda_link0": -1}
        for j in range(p.getNumJoints(self.robot, physicsClientId=c)):
            info = p.getJointInfo(self.robot, j, physicsClientId=c)
            self.link[info[12].decode()] = j
            if info[2] == p.JOINT_PRISMATIC:
                p.resetJointState(self.robot, j, FINGER_OPENING, physicsClientId=c)
        self.body = {}
        for name, body in scene.bodies.items():
            self.body[name] = p.createMultiBody(
                0, self._shape(body.shape), basePosition=list(body.pose.position),
                baseOrientation=list(body.pose.quat), physicsClientId=c,
            )
            p.changeDynamics(self.body[name], -1, collisionMargin=0.0, physicsClientId=c)  # sharp edges
        self.env_pairs = [(self.link[a], self.body[b], (a, b)) for a, b in pairs if b in self.body]
        self.self_pairs = [(self.link[a], self.link[b], (a, b)) for a, b in pairs if b in self.link]

    def _shape(self, shape) -> int:
        if isinstance(shape, Box):
            half = [s / 2 for s in shape.size]
            return p.createCollisionShape(p.GEOM_BOX, halfExtents=half, physicsClientId=self.client)
        assert isinstance(shape, Compound)
        return p.createCollisionShapeArray(
            shapeTypes=[p.GEOM_BOX] * len(shape.parts),
            halfExtents=[[v / 2 for v in s.size] for s, _ in shape.parts],
            collisionFramePositions=[list(pose.position) for _, pose in shape.parts],
            collisionFrameOrientations=[list(pose.quat) for _, pose in shape.parts],
            physicsClientId=self.client,
        )

    def contacts(self, q) -> set[tuple[str, str]]:
        c = self.client
        for j, v in enumerate(q):
            p.resetJointState(self.robot, j, float(v), physicsClientId=c)
        p.performCollisionDetection(physicsClientId=c)
        found = set()
        for link, body, names in self.env_pairs:
            points = p.getContactPoints(self.robot, body, link, -1, physicsClientId=c)
            if any(pt[8] <= 0.0 for pt in points):  # manifolds also keep near, positive-distance points
                found.add(names)
        for la, lb, names in self.self_pairs:
            if p.getClosestPoints(self.robot, self.robot, 0.0, la, lb, physicsClientId=c):
                found.add(names)
        return found

    def close(self) -> None:
        p.disconnect(self.client)


def pair_set(world: CollisionWorld, q) -> set[tuple[str, str]]:
    return {(c.a, c.b) for c in world.contacts(q)}


@pytest.fixture(scope="module")
def world(panda_model, table_scene):
    return CollisionWorld(panda_model, table_scene)


def tcp_config(robot, xyz, seed: int = 0) -> np.ndarray:
    """An IK configuration with the tcp at ``xyz``, gripper pointing down."""
    target = DOWN.copy()
    target[:3, 3] = xyz
    q = solve_ik(robot, target, seed_q=PANDA_HOME, rng=np.random.default_rng(seed))
    assert q is not None
    return q


# ---------------------------------------------------------------------- agreement with PyBullet


def test_agrees_with_pybullet_contacts(panda_model, table_scene):
    world = CollisionWorld(panda_model, table_scene, padding=PYBULLET_MARGIN)
    Q = panda_model.sample(np.random.default_rng(2024), 400)
    bullet = BulletContacts(table_scene, world.pairs())
    try:
        theirs = [bullet.contacts(q) for q in Q]
    finally:
        bullet.close()
    ours = [pair_set(world, q) for q in Q]
    colliding = sum(1 for t in theirs if t)
    assert 50 <= colliding <= len(Q) - 50, colliding  # both kinds occur, plenty of each
    tighter = CollisionWorld(panda_model, table_scene, padding=PYBULLET_MARGIN - TIE_BAND)
    looser = CollisionWorld(panda_model, table_scene, padding=PYBULLET_MARGIN + TIE_BAND)
    ties, mismatched = [], []
    for n, (o, t) in enumerate(zip(ours, theirs)):
        for pair in o ^ t:
            flips = (pair in pair_set(tighter, Q[n])) != (pair in pair_set(looser, Q[n]))
            (ties if flips else mismatched).append((n, pair))
    print(f"PyBullet: {len(Q)} configurations, {colliding} colliding, {len(ties)} ties, {len(mismatched)} mismatches")
    assert not mismatched, f"pairs in one checker only: {mismatched[:5]}"
    assert len(ties) <= 2, ties
    untied = [n for n in range(len(Q)) if not any(n == m for m, _ in ties)]
    verdicts = world.check_batch(Q)
    assert all(verdicts[n] == (not theirs[n]) for n in untied)  # the batch verdicts agree as well


def test_benchmark_baseline_agrees_with_a_held_object(panda_model, table_scene, collision_bench):
    """The benchmark's pybullet-planning-style checker, with a 12 cm bar in the hand."""
    bench = collision_bench
    scene = held_scene(table_scene, size=(0.05, 0.05, 0.12))
    world = CollisionWorld(panda_model, scene, padding=PYBULLET_MARGIN)
    Q = panda_model.sample(np.random.default_rng(3), 300)
    with bench.pybullet_checker(scene, world.pairs()) as baseline:
        theirs = np.array([baseline.valid(q) for q in Q])
    ours = world.check_batch(Q)
    assert 30 <= ours.sum() <= 270
    assert sum(any("held:hook" in (c.a, c.b) for c in world.contacts(q)) for q in Q) >= 5  # the bar does hit things
    ties, mismatches = bench._classify(panda_model, scene, Q, np.flatnonzero(ours != theirs))
    assert not mismatches and len(ties) <= 1


# ---------------------------------------------------------------------- the pair set, from the URDF


def _urdf_oracle() -> tuple[list[str], set[frozenset[str]]]:
    """Collision links and their parent/child pairs, read from the Panda URDF with xml.etree
    (independent of tamp's RobotModel). A link without geometry (``panda_link8``) is looked
    through: its collision-bearing ancestor and descendants are adjacent across it."""
    import xml.etree.ElementTree as ET

    import pybullet_data

    root = ET.parse(Path(pybullet_data.getDataPath()) / "franka_panda" / "panda.urdf").getroot()
    links = [link.get("name") for link in root.findall("link") if link.find("collision") is not None]
    parent = {j.find("child").get("link"): j.find("parent").get("link") for j in root.findall("joint")}
    adjacent = set()
    for link in links:
        up = parent.get(link)
        while up is not None and up not in links:
            up = parent.get(up)
        if up is not None:
            adjacent.add(frozenset((link, up)))
    return links, adjacent


# Self pairs never checked although no joint joins them directly. tamp plans with the gripper
# held open (FINGER_OPENING) and panda_link7 -> panda_link8 -> panda_hand are fixed joints, so
# panda_link7, the hand and both fingers are one rigid body: each pair's contact state is the
# same at every configuration (checking would report always or never). Nothing else is allowed:
# in particular every finger against every arm link (panda_link0..6) must be checked.
ALLOWED_SELF = {
    frozenset(("panda_link7", "panda_leftfinger")),
    frozenset(("panda_link7", "panda_rightfinger")),
    frozenset(("panda_leftfinger", "panda_rightfinger")),
}
# The base link stands on the table it is mounted on: that contact is the mounting.
MOUNTED = {("panda_link0", "table")}
# A held object is gripped by the hand and fingers: touching them is the grasp.
GRIPPING = {"panda_hand", "panda_leftfinger", "panda_rightfinger"}


def _expected_pairs(scene: Scene) -> set[frozenset[str]]:
    links, adjacent = _urdf_oracle()
    held = [f"held:{scene.held.body}"] if scene.held is not None else []
    environment = [name for name in scene.bodies if scene.held is None or name != scene.held.body]
    pairs = {frozenset((a, b)) for i, a in enumerate(links) for b in links[i + 1 :]} - adjacent - ALLOWED_SELF
    pairs |= {frozenset((m, e)) for m in links + held for e in environment if (m, e) not in MOUNTED}
    pairs |= {frozenset((link, h)) for h in held for link in links if link not in GRIPPING}
    return pairs


def test_urdf_oracle_reads_the_panda():
    links, adjacent = _urdf_oracle()
    assert len(links) == 11 and "panda_link8" not in links  # 55 link pairs, 10 across a joint
    assert len(adjacent) == 10 and frozenset(("panda_link7", "panda_hand")) in adjacent


@pytest.mark.parametrize("held", [False, True], ids=["empty-hand", "holding"])
def test_pairs_are_exactly_the_urdf_pairs(panda_model, table_scene, held):
    scene = held_scene(table_scene) if held else table_scene
    pairs = CollisionWorld(panda_model, scene).pairs()
    assert len(pairs) == len({frozenset(p) for p in pairs})  # no pair twice, in either order
    ours, expected = {frozenset(p) for p in pairs}, _expected_pairs(scene)
    assert ours == expected, f"missing {sorted(map(sorted, expected - ours))}, extra {sorted(map(sorted, ours - expected))}"
    self_pairs = [p for p in pairs if all(name.startswith("panda_") for name in p)]
    assert len(self_pairs) == 42  # 55 - 10 parent/child - 3 rigid


def test_pairs_exclude_the_mounting_and_adjacent_links(world):
    pairs = set(world.pairs())
    assert ("panda_link0", "table") not in pairs  # the base stands on the table
    assert ("panda_link0", "rack") in pairs and ("panda_link1", "table") in pairs
    assert ("panda_link5", "panda_link7") in pairs
    assert ("panda_link6", "panda_link7") not in pairs and ("panda_hand", "panda_leftfinger") not in pairs


# ---------------------------------------------------------------------- self-collision and the table


def test_self_collision_folded_but_not_at_home(world):
    assert world.valid(PANDA_HOME)
    assert world.check(PANDA_HOME) is None and world.contacts(PANDA_HOME) == []
    contact = world.check(FOLDED)
    assert contact is not None
    robot_links = set(world.robot.collision_links)
    assert contact.a in robot_links and contact.b in robot_links
    assert not world.valid(FOLDED)


def test_self_collision_can_be_switched_off(panda_model):
    assert CollisionWorld(panda_model, Scene(), self_collision=False).valid(FOLDED)


def test_arm_resting_on_the_table_collides(world, panda_model):
    # Lower the tcp until it is in the table; the hand or fingers touch it first.
    q = tcp_config(panda_model, (0.5, -0.1, -0.005))
    contacts = world.contacts(q)
    assert any(c.b == "table" for c in contacts), contacts
    assert all(c.a != "panda_link0" for c in contacts)


def test_contacts_include_the_first_contact(world, panda_model):
    for q in panda_model.sample(np.random.default_rng(5), 50):
        first, every = world.check(q), world.contacts(q)
        assert (first is None) == (every == [])
        if first is not None:
            assert first in every


# ---------------------------------------------------------------------- the held object


def held_scene(base: Scene, size=(0.05, 0.05, 0.05)) -> Scene:
    """``base`` plus a box held at the tcp (centred between the fingertips)."""
    bodies = dict(base.bodies)
    bodies["hook"] = Body("hook", Box(size), Pose((0.0, 0.0, -1.0)))  # pose ignored while held
    return Scene(robot=base.robot, bodies=bodies, held=Grasp("hook", Pose()))


def test_held_box_collides_with_the_table_when_lowered(panda_model, table_scene):
    world = CollisionWorld(panda_model, held_scene(table_scene))
    assert "hook" not in set(b for _, b in world.pairs())  # removed from the environment
    above = tcp_config(panda_model, (0.25, -0.55, 0.15))
    assert world.valid(above)
    lowered = tcp_config(panda_model, (0.25, -0.55, 0.02))  # box bottom 5 mm into the table
    contacts = world.contacts(lowered)
    assert Contact("held:hook", "table") in contacts
    assert not any(c.a.startswith("panda_") and c.b == "table" for c in contacts)  # only the box
    assert world.distance(above) == pytest.approx(0.15 - 0.025, abs=2e-3)


def test_held_object_ignores_the_gripping_links(panda_model):
    # A 9 cm wide box between the 8 cm open fingers overlaps them: that is the grasp, not a collision.
    world = CollisionWorld(panda_model, held_scene(Scene(), size=(0.09, 0.09, 0.04)))
    assert world.valid(PANDA_HOME)
    pairs = world.pairs()
    assert ("panda_link5", "held:hook") in pairs
    assert not any(b == "held:hook" and a in ("panda_hand", "panda_leftfinger", "panda_rightfinger") for a, b in pairs)


def test_held_object_hits_the_arm(panda_model):
    world = CollisionWorld(panda_model, held_scene(Scene(), size=(0.05, 0.05, 0.05)))
    contacts = world.contacts(FOLDED)
    assert any(c.b == "held:hook" for c in contacts), contacts


# ---------------------------------------------------------------------- batch, distance, scene updates


def test_check_batch_equals_looping_valid(world, panda_model):
    Q = panda_model.sample(np.random.default_rng(9), 300)
    batch = world.check_batch(Q)
    assert batch.dtype == bool and batch.shape == (300,)
    assert list(batch) == [world.valid(q) for q in Q]
    assert 0 < batch.sum() < 300
    assert world.check_batch(np.zeros((0, 7))).shape == (0,)


def test_distance_decreases_towards_the_table(world, panda_model):
    # Below ~15 cm the fingertips (~9 mm under the tcp) are nearer the table than the upper
    # arm, which stays 14 cm above it.
    heights = (0.13, 0.10, 0.07, 0.04, 0.02)
    distances = [world.distance(tcp_config(panda_model, (0.25, -0.55, z))) for z in heights]
    assert all(a > b for a, b in zip(distances, distances[1:])), distances
    assert distances[-1] == pytest.approx(0.02 - 0.009, abs=0.003)
    assert world.distance(tcp_config(panda_model, (0.25, -0.55, -0.01))) == 0.0


def test_distance_matches_brute_force(world, panda_model):
    import fcl

    for q in panda_model.sample(np.random.default_rng(4), 10):
        if not world.valid(q):
            continue
        frames = panda_model.fk(q)
        best = np.inf
        for link in panda_model.collision_links:  # every link's hull surface against every body part
            t = frames[link] @ panda_model.geometry[link][0].origin  # the right finger's is turned
            v, f = panda_model.hull(link)
            model = fcl.BVHModel()
            model.beginModel(len(v), len(f))
            model.addSubModel(v, f)
            model.endModel()
            surface = fcl.CollisionObject(model, fcl.Transform(t[:3, :3], t[:3, 3]))
            for name, body in world.scene.bodies.items():
                if link == "panda_link0" and name == "table":
                    continue  # the mounting
                for obj in body_objects(body):
                    best = min(best, fcl.distance(surface, obj, fcl.DistanceRequest(), fcl.DistanceResult()))
        assert world.distance(q) == pytest.approx(best, abs=1e-9)


def test_set_scene_moves_bodies(panda_model, table_scene):
    world = CollisionWorld(panda_model, table_scene)
    q = tcp_config(panda_model, (0.45, -0.45, 0.10))
    assert world.valid(q)
    in_the_way = table_scene.with_pose("red", Pose((0.45, -0.45, 0.2)))  # where the hand is
    world.set_scene(in_the_way)
    assert world.check(q) is not None and world.check(q).b == "red"
    world.set_scene(table_scene)
    assert world.valid(q)


def test_body_contacts(panda_model, table_scene):
    world = CollisionWorld(panda_model, table_scene)
    assert world.body_contacts("red") == []  # resting on the table: touching is not contact
    assert world.body_contacts("yellow") == []  # resting on the rack
    overlapping = table_scene.with_pose("green", Pose((0.46, -0.29, 0.02)))  # into red and the table
    world.set_scene(overlapping)
    assert world.body_contacts("green") == ["red", "table"]
    assert world.body_contacts("red") == ["green"]


def test_padding_is_a_clearance(panda_model, table_scene):
    padded = CollisionWorld(panda_model, table_scene, padding=0.02, self_padding=0.0)
    plain = CollisionWorld(panda_model, table_scene)
    near = tcp_config(panda_model, (0.25, -0.55, 0.009 + 0.015))  # fingertips 1.5 cm above the table
    far = tcp_config(panda_model, (0.25, -0.55, 0.009 + 0.025))  # 2.5 cm
    assert plain.valid(near) and plain.valid(far)
    assert not padded.valid(near) and padded.check(near).b == "table"
    assert padded.valid(far)
    assert padded.distance(far) == pytest.approx(plain.distance(far) - 0.02, abs=1e-9)
    # Two links get both their paddings: the wrist links are ~1-3 cm apart at home.
    wrist = CollisionWorld(panda_model, Scene(), padding=0.02)
    assert wrist.check(PANDA_HOME) is not None and wrist.check(PANDA_HOME).b in panda_model.collision_links
    assert CollisionWorld(panda_model, Scene(), padding=0.002).valid(PANDA_HOME)
    with pytest.raises(ValueError):
        CollisionWorld(panda_model, Scene(), padding=0.01, self_padding=0.02)
