"""Collision-checking benchmark: our FCL checker against a PyBullet ``getClosestPoints`` checker.

The scene is TableEnv-like: a Panda at the origin standing on a table whose top is at z = 0,
a rack with four legs, and four 5 cm cubes (three on the table, one on the rack). 2,000 arm
configurations are drawn uniformly within the joint limits (seeded) and checked by

* ours, batched: ``CollisionWorld.check_batch`` on all of them (one ``fk_batch`` call);
* ours, one at a time: ``CollisionWorld.check`` per configuration;
* PyBullet, written like pybullet-planning's ``get_collision_fn``: set the joints with
  ``resetJointState``, then ``getClosestPoints(bodyA, bodyB, distance=0, linkIndexA,
  linkIndexB)`` for each non-adjacent self-collision link pair, then for each robot link
  against each obstacle body, stopping at the first hit.

Both use the same pairs (``CollisionWorld.pairs()``: link0 standing on the table excluded,
adjacent links excluded) and the same solids. PyBullet turns each ``.obj`` collision mesh into
its convex hull swept by a 1 mm margin sphere, so our world grows the hulls by that margin
(``padding=PYBULLET_MARGIN``: a link pair collides when its hulls are closer than 2 mm, a link
and a box when closer than 1 mm); the boxes' own margin, which would round their edges, is
set to zero. The script prints the checks per second of each checker, the ratios, and the
agreement count. PyBullet's distances carry errors of ~2e-5 m, so a configuration whose verdict
flips when our padding moves by +-50 um is a numerical tie, reported apart; any other
disagreement is a mismatch, and the script then exits 1.

Run from the repository root::

    python benchmarks/geometry_collision.py                  # 2,000 configurations, ~10 s
    python benchmarks/geometry_collision.py --n 500 --seed 3 --repeat 1

``build_tableenv_like_scene`` and ``pybullet_checker`` are importable by the motion-planning
benchmark.
"""

from __future__ import annotations

import argparse
import sys
import time
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))

from tamp.sim.bullet import pybullet as p  # noqa: E402  (PyBullet without its build banner)

from tamp.geometry.collision import PYBULLET_MARGIN, CollisionWorld, held_name  # noqa: E402
from tamp.geometry.robot import FINGER_OPENING, TCP_OFFSET, RobotModel  # noqa: E402
from tamp.geometry.urdf import resolve_urdf  # noqa: E402
from tamp.geometry.scene import Body, Box, Compound, Cylinder, Mesh, Robot, Scene, Shape, Sphere  # noqa: E402
from tamp.geometry.shapes import to_trimesh  # noqa: E402
from tamp.geometry.transforms import Pose  # noqa: E402

TARGET_RATIO = 5.0  # ours batched vs PyBullet, checks per second
GOAL_RATIO = 10.0
TIE_BAND = 5e-5  # m: disagreements whose verdict flips within this padding change are ties


# ---------------------------------------------------------------------- the scene


def build_tableenv_like_scene() -> Scene:
    """Panda at the origin on a table (top at z = 0), a four-legged rack, four 5 cm cubes."""
    table = Body("table", Box((1.6, 1.6, 0.05)), Pose((0.3, 0.0, -0.025)), movable=False, color=(0.6, 0.45, 0.3, 1))
    top_z, leg = 0.30, 0.02
    legs = tuple(
        (Box((leg, leg, top_z)), Pose((sx * 0.13, sy * 0.23, top_z / 2))) for sx in (-1, 1) for sy in (-1, 1)
    )
    rack_shape = Compound(((Box((0.3, 0.5, 0.02)), Pose((0.0, 0.0, top_z + 0.01))), *legs))
    rack = Body("rack", rack_shape, Pose((0.55, 0.3, 0.0)), movable=False, color=(0.4, 0.4, 0.45, 1))
    cube = Box((0.05, 0.05, 0.05))
    cubes = [
        Body("red", cube, Pose((0.45, -0.3, 0.025)), color=(1, 0, 0, 1)),
        Body("green", cube, Pose((0.55, -0.1, 0.025)), color=(0, 1, 0, 1)),
        Body("blue", cube, Pose((0.35, 0.05, 0.025)), color=(0, 0, 1, 1)),
        Body("yellow", cube, Pose((0.55, 0.3, top_z + 0.02 + 0.025)), color=(1, 1, 0, 1)),
    ]
    bodies = {b.name: b for b in [table, rack, *cubes]}
    return Scene(robot=Robot(), bodies=bodies)


# ---------------------------------------------------------------------- PyBullet baseline


def _collision_shape(shape: Shape, client: int) -> int:
    """A PyBullet collision shape (compounds as a shape array)."""
    if isinstance(shape, Box):
        return p.createCollisionShape(p.GEOM_BOX, halfExtents=[s / 2 for s in shape.size], physicsClientId=client)
    if isinstance(shape, Cylinder):
        return p.createCollisionShape(p.GEOM_CYLINDER, radius=shape.radius, height=shape.height, physicsClientId=client)
    if isinstance(shape, Sphere):
        return p.createCollisionShape(p.GEOM_SPHERE, radius=shape.radius, physicsClientId=client)
    if isinstance(shape, Mesh):
        scale = [shape.scale] * 3
        return p.createCollisionShape(p.GEOM_MESH, fileName=shape.path, meshScale=scale, physicsClientId=client)
    if isinstance(shape, Compound):
        if not all(isinstance(s, Box) for s, _ in shape.parts):
            raise NotImplementedError("the baseline builds compounds of boxes only")
        return p.createCollisionShapeArray(
            shapeTypes=[p.GEOM_BOX] * len(shape.parts),
            halfExtents=[[v / 2 for v in s.size] for s, _ in shape.parts],
            collisionFramePositions=[list(pose.position) for _, pose in shape.parts],
            collisionFrameOrientations=[list(pose.quat) for _, pose in shape.parts],
            physicsClientId=client,
        )
    raise TypeError(f"not a shape: {shape!r}")


def _hull_shape(shape: Shape, client: int) -> int:
    """A PyBullet convex hull of the shape's mesh (swept by Bullet's 1 mm margin)."""
    vertices = to_trimesh(shape).vertices.tolist()
    return p.createCollisionShape(p.GEOM_MESH, vertices=vertices, physicsClientId=client)


class PyBulletChecker:
    """A pybullet-planning-style collision function over named link/body pairs.

    ``pairs`` are (robot link or ``held:<body>``, link or body) names, as
    ``CollisionWorld.pairs()`` gives them; self pairs are checked first, as
    ``get_collision_fn`` does. Owns a ``p.DIRECT`` client: call :meth:`close` (or use ``with``).
    """

    def __init__(self, scene: Scene, pairs: list[tuple[str, str]]) -> None:
        self.client = p.connect(p.DIRECT)
        c = self.client
        base = scene.robot.base
        self.robot = p.loadURDF(
            resolve_urdf(scene.robot.urdf), list(base.position), list(base.quat), useFixedBase=True, physicsClientId=c
        )
        self.link = {"panda_link0": -1}  # the base link is index -1
        self.arm: list[int] = []
        for j in range(p.getNumJoints(self.robot, physicsClientId=c)):
            info = p.getJointInfo(self.robot, j, physicsClientId=c)
            self.link[info[12].decode()] = j
            if info[2] == p.JOINT_PRISMATIC:  # fingers held open, as in RobotModel
                p.resetJointState(self.robot, j, FINGER_OPENING, physicsClientId=c)
            elif info[2] == p.JOINT_REVOLUTE:
                self.arm.append(j)
        self.held = scene.held
        self.bodies: dict[str, int] = {}
        for name, body in scene.bodies.items():
            held = self.held is not None and name == self.held.body
            # The held body moves with the arm, so like the links it is a hull that keeps
            # Bullet's 1 mm margin (our padding grows it too). Fixed and resting bodies are
            # primitives whose margin, which would round their edges, is zeroed: sharp, as in
            # the scene model.
            shape = _hull_shape(body.shape, c) if held else _collision_shape(body.shape, c)
            self.bodies[name] = p.createMultiBody(
                0, shape, basePosition=list(body.pose.position), baseOrientation=list(body.pose.quat), physicsClientId=c
            )
            if not held:
                p.changeDynamics(self.bodies[name], -1, collisionMargin=0.0, physicsClientId=c)
        held = held_name(self.held.body) if self.held is not None else None
        self._self_pairs, self._env_pairs = [], []
        for a, b in pairs:
            query = self._query(a, b, held)
            (self._self_pairs if b in self.link or a == held else self._env_pairs).append(query)

    def _query(self, a: str, b: str, held: str | None) -> tuple[int, int, int, int]:
        """(bodyA, bodyB, linkIndexA, linkIndexB) for one named pair."""
        def ref(name: str) -> tuple[int, int]:
            if name == held:
                return self.bodies[self.held.body], -1
            if name in self.link:
                return self.robot, self.link[name]
            return self.bodies[name], -1

        (body_a, link_a), (body_b, link_b) = ref(a), ref(b)
        return body_a, body_b, link_a, link_b

    def _place_held(self) -> None:
        """Move the held body to the tcp (PyBullet's own hand frame + the tcp offset + grasp)."""
        c = self.client
        state = p.getLinkState(self.robot, self.link["panda_hand"], computeForwardKinematics=True, physicsClientId=c)
        hand = Pose(tuple(state[4]), tuple(state[5]))
        world = hand @ Pose((0.0, 0.0, TCP_OFFSET)) @ self.held.hand_to_object
        body = self.bodies[self.held.body]
        p.resetBasePositionAndOrientation(body, list(world.position), list(world.quat), physicsClientId=c)

    def collision(self, q) -> bool:
        """True when configuration ``q`` is in collision."""
        c = self.client
        for j, v in zip(self.arm, q):
            p.resetJointState(self.robot, j, float(v), physicsClientId=c)
        if self.held is not None:
            self._place_held()
        for body_a, body_b, link_a, link_b in self._self_pairs:
            if p.getClosestPoints(body_a, body_b, 0.0, link_a, link_b, physicsClientId=c):
                return True
        for body_a, body_b, link_a, link_b in self._env_pairs:
            if p.getClosestPoints(body_a, body_b, 0.0, link_a, link_b, physicsClientId=c):
                return True
        return False

    def valid(self, q) -> bool:
        return not self.collision(q)

    def close(self) -> None:
        if self.client is not None and p.isConnected(self.client):
            p.disconnect(self.client)
        self.client = None

    def __enter__(self) -> "PyBulletChecker":
        return self

    def __exit__(self, *exc) -> None:
        self.close()


def pybullet_checker(scene: Scene, pairs: list[tuple[str, str]] | None = None) -> PyBulletChecker:
    """The PyBullet baseline for ``scene`` over ``pairs`` (default: our world's pairs, padded)."""
    if pairs is None:
        robot = RobotModel.load(scene.robot.urdf, scene.robot.base)
        pairs = CollisionWorld(robot, scene, padding=PYBULLET_MARGIN).pairs()
    return PyBulletChecker(scene, pairs)


# ---------------------------------------------------------------------- timing


def _rate(fn, n: int, repeat: int) -> tuple[float, object]:
    """Best-of-``repeat`` checks per second of ``fn()`` (which checks ``n`` configurations)."""
    best, result = float("inf"), None
    for _ in range(repeat):
        start = time.perf_counter()
        result = fn()
        best = min(best, time.perf_counter() - start)
    return n / best, result


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--n", type=int, default=2000, help="configurations (default 2000)")
    parser.add_argument("--seed", type=int, default=0)
    parser.add_argument("--repeat", type=int, default=3, help="timing runs, best taken (default 3)")
    args = parser.parse_args(argv)

    scene = build_tableenv_like_scene()
    robot = RobotModel.load(scene.robot.urdf, scene.robot.base)
    world = CollisionWorld(robot, scene, padding=PYBULLET_MARGIN)
    Q = robot.sample(np.random.default_rng(args.seed), args.n)

    world.check_batch(Q[:10])  # warm-up: caches, first-call overheads
    batch_rate, batch = _rate(lambda: world.check_batch(Q), len(Q), args.repeat)
    single_rate, single = _rate(lambda: np.array([world.check(q) is None for q in Q]), len(Q), args.repeat)
    with pybullet_checker(scene, world.pairs()) as baseline:
        pb_rate, pb = _rate(lambda: np.array([baseline.valid(q) for q in Q]), len(Q), args.repeat)
    plain = CollisionWorld(robot, scene)  # our default, padding 0 (not compared: other solids)
    plain.check_batch(Q[:10])
    plain_rate, _ = _rate(lambda: plain.check_batch(Q), len(Q), args.repeat)

    agree = int(np.sum(batch == pb))
    ties, mismatches = _classify(robot, scene, Q, np.flatnonzero(batch != pb))
    print(f"configurations: {len(Q)} (seed {args.seed}), collision-free: {int(pb.sum())}, colliding: {int((~pb).sum())}")
    print(f"pairs checked: {len(world.pairs())} (self-collision included), padding {PYBULLET_MARGIN} m (PyBullet's margin)")
    print(f"ours check_batch:    {batch_rate:10,.0f} checks/s   ({batch_rate / pb_rate:5.1f}x PyBullet)")
    print(f"ours check (single): {single_rate:10,.0f} checks/s   ({single_rate / pb_rate:5.1f}x PyBullet)")
    print(f"PyBullet getClosestPoints: {pb_rate:4,.0f} checks/s")
    print(f"(ours check_batch with padding 0: {plain_rate:,.0f} checks/s)")
    print(
        f"agreement with PyBullet: {agree}/{len(Q)} ({len(ties)} numerical ties within {TIE_BAND * 1e6:.0f} um, "
        f"{len(mismatches)} mismatches); check == check_batch: {int(np.sum(single == batch))}/{len(Q)}"
    )
    ratio = batch_rate / pb_rate
    verdict = "goal met" if ratio >= GOAL_RATIO else "target met" if ratio >= TARGET_RATIO else "TARGET MISSED"
    print(f"batched ratio {ratio:.1f}x: {verdict} (target {TARGET_RATIO:.0f}x, goal {GOAL_RATIO:.0f}x)")
    for n in np.flatnonzero(batch != pb)[:10]:
        kind = "tie" if n in ties else "MISMATCH"
        print(f"  {kind} at configuration {n}: ours free={batch[n]}, PyBullet free={pb[n]}, ours: {world.check(Q[n])}")
    return 1 if mismatches else 0


def _classify(robot: RobotModel, scene: Scene, Q: np.ndarray, disagreements: np.ndarray) -> tuple[set[int], list[int]]:
    """Split disagreements into numerical ties (our verdict changes within +-TIE_BAND of
    padding) and real mismatches."""
    if len(disagreements) == 0:
        return set(), []
    tighter = CollisionWorld(robot, scene, padding=PYBULLET_MARGIN - TIE_BAND).check_batch(Q[disagreements])
    looser = CollisionWorld(robot, scene, padding=PYBULLET_MARGIN + TIE_BAND).check_batch(Q[disagreements])
    ties = {int(n) for n, a, b in zip(disagreements, tighter, looser) if a != b}
    return ties, [int(n) for n in disagreements if n not in ties]


if __name__ == "__main__":
    sys.exit(main())
