"""A scene as a dynamic PyBullet world: gravity, masses, friction, joint motors, grasping by contact.

The bodies are built by :class:`tamp.sim.world.PyBulletWorld`'s shape code; here movable
bodies (``Body.movable``: boxes, the hook) get a mass (:func:`mass_of`) and every body a
friction (:func:`friction_of`; movable ones with friction anchors, without which a pushed
box creeps sideways along the pusher); fixed ones (table, rack) stay static. The Panda has
a fixed base; its arm joints and fingers are driven by PyBullet's POSITION_CONTROL motors
with the URDF's effort and velocity limits, so a commanded target is tracked, not
teleported to. Nothing but contact moves a body, except :meth:`PhysicsWorld.set_body_pose`
(a fault's teleport) and the held object's constraint.

Grasping is physical up to the last moment: the (coupled) fingers close with a limited
force until both touch the object (PyBullet contact points), and only then is the object
tied to the hand by a fixed constraint with a force limit (:data:`GRASP_FORCE`), so that a
grasp's rigidity does not hang on the softness of PyBullet's contacts.
:meth:`PhysicsWorld.attach` refuses without finger contact. Placing removes the constraint
and opens the fingers. With ``weld=False`` no constraint is made: the squeezing fingers'
friction alone holds the object (in trials it held a box and the hook to 0.1-0.3 mm of
slip over a transfer), and the object counts as dropped once a finger loses it.

Slip. At attachment the object's pose in the tcp frame is recorded; :meth:`PhysicsWorld.slip`
is the distance (m) of its origin from there, now. A policy reports the largest slip over
the segments the object is held in (``SkillRun.details["slip_max"]``), and the offset of the
grasp the fingers made from the planned one (``details["grasp_error"]``). Measured on
TableEnv (tests/execute): slip under 0.5 mm over every transfer, push or pull, grasps
within 0.2 mm of the planned ones.

The real-time factor (simulated over wall-clock seconds spent in :meth:`PhysicsWorld.step`)
is :attr:`PhysicsWorld.real_time_factor`.
"""

from __future__ import annotations

import math
import time as _time
from dataclasses import dataclass, replace

import numpy as np
from tamp.sim.bullet import pybullet as p

from tamp.geometry.robot import FINGER_OPENING, TCP_LINK, TCP_OFFSET
from tamp.geometry.scene import Body, Box, Compound, Cylinder, Grasp, Mesh, Scene, Sphere
from tamp.geometry.shapes import to_trimesh
from tamp.geometry.transforms import Pose
from tamp.sim.world import PyBulletWorld

GRAVITY = -9.81  # m/s^2
OBJECT_MASS = 0.15  # kg: a movable body that is not a compound (a 5 cm box: ~1200 kg/m^3, a wooden block)
TOOL_MASS = 0.2  # kg: a movable compound (the L-shaped hook), split over its parts by volume
# Lateral friction coefficients. PyBullet multiplies the two bodies' values at a contact:
# box on table 0.3, box on box 0.36, hook head on box 0.6 (atan: 31 degrees, the cone in
# which skills.hook's flush head pushes a box without sliding along it), finger on box 0.9.
OBJECT_FRICTION = 0.6  # movable bodies (wood or plastic)
TOOL_FRICTION = 1.0  # a movable compound (the hook: a rubber-tipped tool)
FIXED_FRICTION = 0.5  # table, rack
FINGER_FRICTION = 1.5  # the Panda's rubber pads
SPINNING_FRICTION = 1e-3  # m: damps a box spinning on its face after a push
FINGER_FORCE = 20.0  # N per finger: the URDF's effort limit of the finger joints
FINGER_CLOSED = 0.0  # finger joint target while grasping (the force limit stops it on the object)
FINGER_COUPLING = 50.0  # N: force limit of the constraint that keeps the two fingers symmetric
GRASP_FORCE = 200.0  # N: force limit of the hand-object constraint (the fingers' friction would hold ~60 N)
ARM_GAINS = (0.2, 1.0)  # POSITION_CONTROL position and velocity gains (PyBullet's defaults are 0.1, 1.0)
SOLVER_ITERATIONS = 25  # PyBullet's default is 50: half costs ~30 % less per step, slid boxes end as near (+-0.5 mm)
TOUCH_DISTANCE = 1e-3  # m: a finger this close to the object touches it (Bullet keeps ~contact margin apart)


def mass_of(body: Body) -> float:
    """A movable body's mass (kg); fixed bodies are static (0)."""
    if not body.movable:
        return 0.0
    return TOOL_MASS if isinstance(body.shape, Compound) else OBJECT_MASS


def friction_of(body: Body) -> float:
    """A body's lateral friction coefficient (see the constants)."""
    if not body.movable:
        return FIXED_FRICTION
    return TOOL_FRICTION if isinstance(body.shape, Compound) else OBJECT_FRICTION


def _volume(shape) -> float:
    if isinstance(shape, Box):
        return float(np.prod(shape.size))
    if isinstance(shape, Cylinder):
        return float(np.pi * shape.radius**2 * shape.height)
    if isinstance(shape, Sphere):
        return float(4 / 3 * np.pi * shape.radius**3)
    if isinstance(shape, Mesh):
        return float(abs(to_trimesh(shape).volume))
    return sum(_volume(part) for part, _ in shape.parts)


def _flat_parts(shape, local: Pose = Pose()) -> list[tuple[object, Pose]]:
    """A (nested) compound's primitives with their poses in the body frame, in ``_shape``'s order."""
    if not isinstance(shape, Compound):
        return [(shape, local)]
    return [item for part, pose in shape.parts for item in _flat_parts(part, local @ pose)]


class _DynamicWorld(PyBulletWorld):
    """PyBulletWorld whose movable bodies have mass (the shapes are built by the base class)."""

    def _add(self, body: Body) -> int:
        mass = mass_of(body)
        if mass == 0.0:
            return super()._add(body)
        cols, viss = self._shape(body.shape, Pose(), list(body.color))
        kw = {"physicsClientId": self.client}
        if len(cols) == 1:
            return p.createMultiBody(mass, cols[0], viss[0], body.pose.position, body.pose.quat, **kw)
        # A compound: a massless-looking base at the body frame (so the base pose *is* the
        # body pose: PyBullet reports a base's inertial frame) and one child link per part,
        # each with its share of the mass centred on the part.
        parts = _flat_parts(body.shape)
        volumes = np.array([_volume(part) for part, _ in parts])
        masses = (mass * volumes / volumes.sum()).tolist()
        n = len(cols)
        return p.createMultiBody(
            1e-4, -1, -1, body.pose.position, body.pose.quat,
            linkMasses=masses, linkCollisionShapeIndices=cols, linkVisualShapeIndices=viss,
            linkPositions=[(0, 0, 0)] * n, linkOrientations=[(0, 0, 0, 1)] * n,
            linkInertialFramePositions=[pose.position for _, pose in parts],
            linkInertialFrameOrientations=[(0, 0, 0, 1)] * n,
            linkParentIndices=[0] * n, linkJointTypes=[p.JOINT_FIXED] * n, linkJointAxis=[(0, 0, 1)] * n, **kw,
        )  # fmt: skip


@dataclass
class Attachment:
    """The held object: its constraint and its pose in the tcp frame when it was attached."""

    body: str
    constraint: int  # -1: held by friction (``weld=False``)
    hand_to_object: Pose  # tcp frame -> object, at attachment


class PhysicsWorld:
    """A dynamic simulation of ``scene`` (PyBullet DIRECT, one private client).

    ``sim`` is the underlying :class:`PyBulletWorld` (robot and body ids, link poses,
    contact queries); ``bodies`` maps every body name to its PyBullet id. ``seed`` seeds
    :attr:`rng` (the simulation itself is deterministic) for whoever perturbs this world.
    A scene whose hand holds an object starts with the fingers closed on it.
    """

    def __init__(self, scene: Scene, *, seed: int = 0, dt: float = 1 / 240, weld: bool = True) -> None:
        self.sim = _DynamicWorld(scene)
        self.weld = weld  # hold grasped objects by a constraint (True) or by finger friction alone
        self.client, self.robot, self.bodies = self.sim.client, self.sim.robot, self.sim.bodies
        self.scene = scene  # shapes, colours and fixed bodies' poses for observe()
        self.dt = dt
        self.rng = np.random.default_rng(seed)
        self.time = 0.0
        self._wall = 0.0
        self._attached: Attachment | None = None
        self._steps = 0  # simulation steps taken (keys the per-step slip cache)
        self._slip: tuple | None = None
        self.film = None  # a tamp.execute.film.Film, when the run is filmed (tamp execute --render)
        kw = self._kw = {"physicsClientId": self.client}
        p.setGravity(0, 0, GRAVITY, **kw)
        p.setTimeStep(dt, **kw)
        p.setPhysicsEngineParameter(numSolverIterations=SOLVER_ITERATIONS, **kw)
        self.joints = list(self.sim.joints)
        self.finger_joints = list(self.sim.fingers)
        info = [p.getJointInfo(self.robot, j, **kw) for j in self.joints + self.finger_joints]
        self.effort = {j: float(i[10]) for j, i in zip(self.joints + self.finger_joints, info)}
        self.velocity = {j: float(i[11]) for j, i in zip(self.joints + self.finger_joints, info)}
        self.finger_links = [self.sim.links[n] for n in ("panda_leftfinger", "panda_rightfinger")]
        self.hand = self.sim.links[TCP_LINK]
        for name, body_id in self.bodies.items():
            body = scene.body(name)
            friction = friction_of(body)
            for link in range(-1, p.getNumJoints(body_id, **kw)):
                # Friction anchors: without them a box pushed on a face creeps sideways along the pusher.
                p.changeDynamics(body_id, link, lateralFriction=friction, spinningFriction=SPINNING_FRICTION,
                                 frictionAnchor=body.movable, **kw)  # fmt: skip
        for link in self.finger_links:
            p.changeDynamics(self.robot, link, lateralFriction=FINGER_FRICTION, **kw)
        if len(self.finger_joints) == 2:
            # The Panda's fingers are coupled (one motor): without this a grasp drifts to one side
            # and holds the object off-centre. PyBullet's own Panda example couples them so.
            gear = p.createConstraint(self.robot, self.finger_joints[0], self.robot, self.finger_joints[1],
                                      p.JOINT_GEAR, (1, 0, 0), (0, 0, 0), (0, 0, 0), **kw)  # fmt: skip
            p.changeConstraint(gear, gearRatio=-1, erp=0.1, maxForce=FINGER_COUPLING, **kw)
        self.command_arm(scene.robot.q)
        self.command_fingers(FINGER_OPENING)
        if scene.held is not None:
            self._start_holding(scene.held)

    # -- life cycle -----------------------------------------------------------
    def close(self) -> None:
        self.sim.close()
        self.client = None

    def __enter__(self) -> "PhysicsWorld":
        return self

    def __exit__(self, *exc) -> None:
        self.close()

    # -- time -----------------------------------------------------------------
    def step(self, n: int = 1) -> None:
        """Advance the simulation ``n`` steps of ``dt``."""
        start = _time.perf_counter()
        for _ in range(n):
            p.stepSimulation(**self._kw)
        self._wall += _time.perf_counter() - start
        self._steps += n
        if not self.weld and self._attached is not None and not all(self.finger_contacts(self._attached.body)):
            self._attached, self._slip = None, None  # held by friction, and a finger lost it: dropped
        self.time += n * self.dt
        if self.film is not None:
            self.film.take(self)

    @property
    def real_time_factor(self) -> float:
        """Simulated seconds per wall-clock second spent stepping (inf before the first step)."""
        return self.time / self._wall if self._wall > 0 else float("inf")

    # -- robot ----------------------------------------------------------------
    def q(self) -> list[float]:
        """The arm's joint values (rad)."""
        return [s[0] for s in p.getJointStates(self.robot, self.joints, **self._kw)]

    def qd(self) -> list[float]:
        return [s[1] for s in p.getJointStates(self.robot, self.joints, **self._kw)]

    def fingers(self) -> list[float]:
        """The finger joint values (m from the centre, each)."""
        return [s[0] for s in p.getJointStates(self.robot, self.finger_joints, **self._kw)]

    def finger_speeds(self) -> list[float]:
        return [s[1] for s in p.getJointStates(self.robot, self.finger_joints, **self._kw)]

    def command_arm(self, q, qd=None) -> None:
        """Position targets for the arm joints (with optional target velocities), within the URDF's limits."""
        qd = [0.0] * len(self.joints) if qd is None else qd
        for j, target, velocity in zip(self.joints, q, qd):
            p.setJointMotorControl2(self.robot, j, p.POSITION_CONTROL, targetPosition=float(target),
                                    targetVelocity=float(velocity), force=self.effort[j], maxVelocity=self.velocity[j],
                                    positionGain=ARM_GAINS[0], velocityGain=ARM_GAINS[1], **self._kw)  # fmt: skip

    def command_fingers(self, value: float) -> None:
        """A position target for both fingers (m each), pushed with at most :data:`FINGER_FORCE`."""
        for j in self.finger_joints:
            p.setJointMotorControl2(self.robot, j, p.POSITION_CONTROL, targetPosition=float(value), force=FINGER_FORCE,
                                    maxVelocity=self.velocity[j], **self._kw)  # fmt: skip

    def tcp(self) -> np.ndarray:
        """The tcp's world transform (4x4): :data:`TCP_OFFSET` along the hand's z axis."""
        return self.sim.link_pose(TCP_LINK) @ Pose((0.0, 0.0, TCP_OFFSET)).matrix()

    # -- bodies ---------------------------------------------------------------
    def pose(self, name: str) -> Pose:
        position, quat = p.getBasePositionAndOrientation(self.bodies[name], **self._kw)
        return Pose(tuple(position), tuple(quat))

    def set_body_pose(self, name: str, pose: Pose) -> None:
        """Teleport a body (at rest). Moving the held body re-attaches it at its new offset."""
        body = self.bodies[name]
        p.resetBasePositionAndOrientation(body, pose.position, pose.quat, **self._kw)
        p.resetBaseVelocity(body, (0, 0, 0), (0, 0, 0), **self._kw)
        if self._attached is not None and self._attached.body == name:
            self._constrain(name)

    def velocity_of(self, name: str) -> float:
        return float(np.linalg.norm(p.getBaseVelocity(self.bodies[name], **self._kw)[0]))

    # -- contact --------------------------------------------------------------
    def finger_contacts(self, name: str) -> tuple[bool, bool]:
        """Whether the left and the right finger touch ``name``."""
        body = self.bodies[name]
        return tuple(bool(p.getClosestPoints(self.robot, body, TOUCH_DISTANCE, linkIndexA=link, **self._kw))
                     for link in self.finger_links)  # type: ignore[return-value]  # fmt: skip

    def touching(self, a: str, b: str) -> bool:
        """Whether bodies ``a`` and ``b`` are in contact (PyBullet contact points after the last step)."""
        return bool(p.getContactPoints(self.bodies[a], self.bodies[b], **self._kw))

    def grasp_contact(self, name: str) -> bool:
        """Both fingers in contact with ``name`` (contact points of the last step)."""
        body = self.bodies[name]
        return all(p.getContactPoints(self.robot, body, linkIndexA=link, **self._kw) for link in self.finger_links)

    # -- grasping -------------------------------------------------------------
    @property
    def held(self) -> str | None:
        return None if self._attached is None else self._attached.body

    def hand_to_object(self, name: str) -> Pose:
        """``name``'s pose in the tcp frame, now."""
        # PyBullet's own transform arithmetic: this runs twice per control tick (slip).
        state = p.getLinkState(self.robot, self.hand, computeForwardKinematics=True, **self._kw)
        tcp = p.multiplyTransforms(state[4], state[5], (0.0, 0.0, TCP_OFFSET), (0.0, 0.0, 0.0, 1.0))
        inverse = p.invertTransform(*tcp)
        position, quat = p.getBasePositionAndOrientation(self.bodies[name], **self._kw)
        local = p.multiplyTransforms(*inverse, position, quat)
        return Pose(tuple(local[0]), tuple(local[1]))

    def attach(self, name: str) -> bool:
        """Tie ``name`` to the hand where it is now; refused (False) unless both fingers touch it."""
        if self._attached is not None:
            return self._attached.body == name
        if not self.grasp_contact(name):
            return False
        self._constrain(name)
        return True

    def _constrain(self, name: str) -> None:
        """A fixed hand-object constraint at the current relative pose (replacing any old one)."""
        if self._attached is not None and self._attached.constraint >= 0:
            p.removeConstraint(self._attached.constraint, **self._kw)
        if not self.weld:
            self._attached, self._slip = Attachment(name, -1, self.hand_to_object(name)), None
            return
        state = p.getLinkState(self.robot, self.hand, computeForwardKinematics=True, **self._kw)
        # PyBullet's parent frame is the link's inertial frame (state[0:2]), not its URDF frame.
        com = Pose(tuple(state[0]), tuple(state[1])).matrix()
        local = Pose.from_matrix(np.linalg.inv(com) @ self.pose(name).matrix())
        cid = p.createConstraint(self.robot, self.hand, self.bodies[name], -1, p.JOINT_FIXED, (0, 0, 0),
                                 local.position, (0, 0, 0), local.quat, (0, 0, 0, 1), **self._kw)  # fmt: skip
        p.changeConstraint(cid, maxForce=GRASP_FORCE, **self._kw)
        self._attached = Attachment(name, cid, self.hand_to_object(name))
        self._slip = None

    def detach(self) -> str | None:
        """Remove the hand-object constraint (the fingers stay as they are); the body it held."""
        if self._attached is None:
            return None
        name = self._attached.body
        if self._attached.constraint >= 0:
            p.removeConstraint(self._attached.constraint, **self._kw)
        self._attached, self._slip = None, None
        return name

    def release(self) -> str | None:
        """Let go: remove the constraint and open the fingers (a drop, or the end of a place)."""
        name = self.detach()
        self.command_fingers(FINGER_OPENING)
        return name

    def slip(self) -> float:
        """How far (m) the held object's origin moved in the hand since it was attached (0 without one)."""
        if self._attached is None:
            return 0.0
        if self._slip is None or self._slip[0] != self._steps:  # asked by the policy and by f_T every tick
            now = self.hand_to_object(self._attached.body).position
            self._slip = (self._steps, float(math.dist(now, self._attached.hand_to_object.position)))
        return self._slip[1]

    def loosen(self, distance: float) -> bool:
        """Slip fault: shift the held object ``distance`` m along the tcp's z axis (out of the
        hand: down in a top-down grasp). Re-attached there when a finger still touches it, else
        dropped. True when it is still held."""
        if self._attached is None:
            return False
        name = self._attached.body
        moved = Pose((0.0, 0.0, float(distance))) @ self.hand_to_object(name)
        self.detach()
        pose = Pose.from_matrix(self.tcp() @ moved.matrix())
        p.resetBasePositionAndOrientation(self.bodies[name], pose.position, pose.quat, **self._kw)
        p.resetBaseVelocity(self.bodies[name], (0, 0, 0), (0, 0, 0), **self._kw)
        if all(self.finger_contacts(name)):  # still between the fingers (closest points: no step yet)
            self._constrain(name)
            return True
        self.command_fingers(FINGER_OPENING)
        return False

    def _start_holding(self, grasp: Grasp) -> None:
        """Put the held object at its grasp and close the fingers on it (a scene that starts held)."""
        pose = Pose.from_matrix(self.tcp() @ grasp.hand_to_object.matrix())
        self.command_fingers(FINGER_CLOSED)
        for _ in range(int(1.0 / self.dt)):
            self.set_body_pose(grasp.body, pose)  # held in place while the fingers close on it
            self.step()
            if self.grasp_contact(grasp.body) and max(abs(v) for v in self.finger_speeds()) < 1e-3:
                break
        self.time, self._wall = 0.0, 0.0
        self.attach(grasp.body)  # refused (the body falls) when the fingers found nothing between them

    # -- observation ----------------------------------------------------------
    def observe(self) -> Scene:
        """The scene as simulated: movable bodies' poses, the arm's q, the held object with its grasp."""
        bodies = {name: body.moved(self.pose(name)) if body.movable else body
                  for name, body in self.scene.bodies.items()}  # fmt: skip
        held = None if self._attached is None else Grasp(self._attached.body, self.hand_to_object(self._attached.body))
        return Scene(replace(self.scene.robot, q=tuple(self.q())), bodies, held)
