"""Robot kinematics from a URDF: forward kinematics (one configuration or a batch), the tcp
Jacobian, joint limits and the links' collision geometry.

The URDF is read by :mod:`tamp.geometry.urdf` (``xml.etree``) rather than through PyBullet so
that kinematics is plain numpy, and link hulls come from :mod:`tamp.geometry.hull`: ``fk_batch`` evaluates thousands of configurations with a handful of array operations,
which is what the batched collision checker and the IK restarts are built on. The result is
cross-checked against PyBullet in ``tests/geometry/test_kinematics.py``.

Conventions:

- ``q`` holds the arm joints only (the revolute/continuous joints, in chain order: for the Panda
  ``panda_joint1`` ... ``panda_joint7``). Prismatic joints (the Panda's two fingers) are held at
  :data:`FINGER_OPENING` (clipped to their limits), so the gripper is rigid and open.
- Link transforms are 4x4 world-frame matrices of the URDF link frames; the robot's base pose
  is folded in.
- ``tcp`` is a pseudo-link: ``panda_hand`` translated :data:`TCP_OFFSET` along its z axis, i.e.
  between the fingertips, z pointing out of the gripper.
- The Jacobian is geometric, rows ``[v; w]`` (linear then angular velocity of the tcp, world
  frame) per unit joint velocity.

``adjacent`` holds the link pairs never checked for self-collision, because their contact state
is the same at every configuration or by design: (1) parent/child links (the nearest ancestor
with geometry: ``panda_link7``/``panda_hand`` through the geometry-less ``panda_link8``);
(2) links with no joint between them (hand and fingers, ``panda_link7`` and fingers, the two
fingers), whose relative pose is constant; (3) links within 2 mm of each other at every one of
200 seeded random configurations (touching by construction; none for the Panda beyond (1)
and (2)). For the Panda that leaves 42 of the 55 pairs of its 11 collision links.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from functools import lru_cache

import numpy as np

from tamp.errors import TampError
from tamp.geometry.hull import convex_hull, offset_hull
from tamp.geometry.scene import PANDA_URDF
from tamp.geometry.transforms import Pose
from tamp.geometry.urdf import Joint, LinkGeometry, parse_urdf, resolve_urdf

__all__ = ["FINGER_OPENING", "TCP", "TCP_LINK", "TCP_OFFSET", "RobotModel"]

FINGER_OPENING = 0.04  # m, per finger: the Panda gripper held fully open
TCP = "tcp"  # name of the tool-centre-point pseudo-link
TCP_LINK = "panda_hand"  # the link the tcp is rigidly attached to
TCP_OFFSET = 0.1034  # m along the hand's z axis: between the fingertips

# Pairs of collision links that are within this distance at every sampled configuration are
# treated as adjacent (never checked for self-collision): they touch by design, and a small
# padding would otherwise report them as colliding everywhere.
ADJACENT_DISTANCE = 2e-3
ADJACENT_SAMPLES = 200


# ---------------------------------------------------------------------- kinematics helpers


def _skew4(axis: np.ndarray) -> np.ndarray:
    """The cross-product matrix of ``axis`` embedded in a 4x4 (zero translation row/column)."""
    k = np.zeros((4, 4))
    k[:3, :3] = [[0.0, -axis[2], axis[1]], [axis[2], 0.0, -axis[0]], [-axis[1], axis[0], 0.0]]
    return k


def _translation(axis: np.ndarray, value: float) -> np.ndarray:
    out = np.eye(4)
    out[:3, 3] = value * axis
    return out


@dataclass(frozen=True, eq=False)
class _Frame:
    """A link frame: ``T = T_parent @ origin @ Rot(axis, q[qi])`` (no rotation when ``qi`` < 0)."""

    name: str
    parent: int  # index into the frame list, -1 for the root (placed at the base pose)
    origin: np.ndarray
    qi: int = -1  # arm-joint index driving this frame, -1 when rigid on its parent
    axis: np.ndarray = field(default_factory=lambda: np.zeros(3))


@dataclass(frozen=True, eq=False)
class _Tables:
    """Forward kinematics precomputed as a few stacked arrays.

    A joint frame k is ``T_k = T_{anchor_k} @ (A_k + sin(q) B_k + (1 - cos(q)) C_k)``: Rodrigues'
    formula with the constant transform from the anchor (the nearest moving ancestor, or the
    world) folded in, so a joint costs one matrix product. Every frame (moving or not) is then
    ``T_{anchor} @ offset`` -- one broadcast product for all links at once.
    """

    joint_qi: np.ndarray  # (J,) arm-joint index of each moving frame, in chain order
    joint_anchor: list[int]  # (J,) index into [world, moving frames...] of each moving frame's anchor
    abc: np.ndarray  # (3, J, 4, 4): A, B, C
    frame_anchor: np.ndarray  # (L,) index into [world, moving frames...]
    frame_offset: np.ndarray  # (L, 4, 4)


def _tables(frames: list[_Frame], base: np.ndarray) -> _Tables:
    moving: list[int] = []
    anchor: list[int] = []  # per frame, into [world, moving...]
    offset: list[np.ndarray] = []
    joint_anchor, abc, qi = [], [], []
    for i, f in enumerate(frames):
        # A moving parent anchors itself with an identity offset, so one rule covers both.
        up_anchor, up_offset = (0, base) if f.parent < 0 else (anchor[f.parent], offset[f.parent])
        fixed = up_offset @ f.origin
        if f.qi < 0:
            anchor.append(up_anchor)
            offset.append(fixed)
            continue
        k = _skew4(f.axis)
        joint_anchor.append(up_anchor)
        abc.append((fixed, fixed @ k, fixed @ k @ k))
        qi.append(f.qi)
        moving.append(i)
        anchor.append(len(moving))  # the frame anchors itself
        offset.append(np.eye(4))
    return _Tables(
        joint_qi=np.array(qi, dtype=np.int64),
        joint_anchor=joint_anchor,
        abc=np.array(abc).transpose(1, 0, 2, 3).copy(),
        frame_anchor=np.array(anchor, dtype=np.int64),
        frame_offset=np.array(offset),
    )


# ---------------------------------------------------------------------- the model


class RobotModel:
    """Kinematics and collision geometry of a URDF robot at a base pose. Use :meth:`load`."""

    def __init__(self, urdf: str = PANDA_URDF, base: Pose = Pose()) -> None:
        self.urdf = resolve_urdf(urdf)
        self.base = base
        order, joints, geometry = parse_urdf(self.urdf)
        movable = [joints[n] for n in order if n in joints and joints[n].kind in ("revolute", "continuous")]
        self.arm_joints: list[str] = [j.name for j in movable]
        # Continuous joints (no limits) are sampled over one turn.
        self.lower = np.array([j.lower if math.isfinite(j.lower) else -math.pi for j in movable])
        self.upper = np.array([j.upper if math.isfinite(j.upper) else math.pi for j in movable])
        self.joints = joints
        self._frames = self._build_frames(order, joints)
        self.links: list[str] = [f.name for f in self._frames]  # fk_batch's link axis; "tcp" last
        self.link_index = {name: i for i, name in enumerate(self.links)}
        self.geometry: dict[str, list[LinkGeometry]] = {n: g for n, g in geometry.items() if g}
        self.collision_links: list[str] = [n for n in order if n in self.geometry]
        self._kin = _tables(self._frames, self.base.matrix())
        self._tcp = self.link_index[TCP]
        # Moving frames the tcp depends on (the Jacobian's columns), as (moving index, arm index).
        chain = self._chain(self._tcp)
        moving = [i for i, f in enumerate(self._frames) if f.qi >= 0]
        self._tcp_joints = [(moving.index(i), self._frames[i].qi, self._frames[i].axis) for i in chain if i in moving]
        self._hulls: dict[tuple[str, int, float], tuple[np.ndarray, np.ndarray]] = {}
        # Link pairs never checked for self-collision (see _parent_child_pairs, _rigid_pairs,
        # _always_touching_pairs): their contact state does not tell configurations apart.
        self.adjacent: set[frozenset[str]] = self._parent_child_pairs() | self._rigid_pairs()
        self.adjacent |= self._always_touching_pairs()

    # -------------------------------------------------------------- construction

    @staticmethod
    def load(urdf: str = PANDA_URDF, base: Pose = Pose()) -> "RobotModel":
        """The model of ``urdf`` at ``base``, built once per (urdf, base) and shared."""
        return _load_cached(urdf, base)

    def _build_frames(self, order: list[str], joints: dict[str, Joint]) -> list[_Frame]:
        index = {name: i for i, name in enumerate(order)}
        arm = {name: i for i, name in enumerate(self.arm_joints)}
        frames = [_Frame(order[0], -1, np.eye(4))]
        for name in order[1:]:
            j = joints[name]
            origin = j.origin
            if j.kind == "prismatic":  # a gripper joint: held open, so folded into the origin
                opening = float(np.clip(FINGER_OPENING, j.lower, j.upper))
                origin = origin @ _translation(j.axis, opening)
            frames.append(_Frame(name, index[j.parent], origin, arm.get(j.name, -1), j.axis))
        if TCP_LINK not in index:
            raise TampError(f"{self.urdf}: no link {TCP_LINK} to attach the tcp to")
        tcp = np.eye(4)
        tcp[2, 3] = TCP_OFFSET
        frames.append(_Frame(TCP, index[TCP_LINK], tcp))
        return frames

    def _chain(self, index: int) -> list[int]:
        """Frame indices from the root to ``index``, root first."""
        chain = []
        while index >= 0:
            chain.append(index)
            index = self._frames[index].parent
        return chain[::-1]

    def parent_collision_link(self, link: str) -> str | None:
        """The nearest ancestor with collision geometry (panda_hand -> panda_link7 via link8)."""
        i = self._frames[self.link_index[link]].parent
        while i >= 0 and self.links[i] not in self.geometry:
            i = self._frames[i].parent
        return self.links[i] if i >= 0 else None

    def is_static(self, link: str) -> bool:
        """True when no arm joint moves ``link`` (the base link): its pose is the same at every q."""
        return int(self._kin.frame_anchor[self.link_index[link]]) == 0

    def rigid_with(self, a: str, b: str) -> bool:
        """True when no joint lies between links ``a`` and ``b`` (their relative pose is constant)."""
        anchor = self._kin.frame_anchor
        return int(anchor[self.link_index[a]]) == int(anchor[self.link_index[b]])

    def _parent_child_pairs(self) -> set[frozenset[str]]:
        """Each collision link with its nearest collision-geometry ancestor: joined by a joint."""
        pairs = set()
        for link in self.collision_links:
            parent = self.parent_collision_link(link)
            if parent is not None:
                pairs.add(frozenset((link, parent)))
        return pairs

    def _rigid_pairs(self) -> set[frozenset[str]]:
        """Collision links with no joint between them (panda_link7, hand, fingers).

        Their relative pose is constant, so whether they touch is the same at every
        configuration: either always (then checking reports every configuration as colliding)
        or never (then checking is wasted work).
        """
        links = self.collision_links
        return {frozenset((a, b)) for i, a in enumerate(links) for b in links[i + 1 :] if self.rigid_with(a, b)}

    def _always_touching_pairs(self) -> set[frozenset[str]]:
        """Link pairs within :data:`ADJACENT_DISTANCE` at every one of a fixed set of samples.

        Such pairs touch by construction across a joint, so checking them would only ever
        report a collision (none for the Panda: its touching pairs are parent/child or rigid).
        The samples are the zero configuration and ``ADJACENT_SAMPLES`` random ones from a fixed
        seed, so the set is a deterministic property of the model.
        """
        import fcl  # local: kinematics alone does not need FCL

        rng = np.random.default_rng(0)
        samples = np.vstack([np.zeros(len(self.arm_joints)), self.sample(rng, ADJACENT_SAMPLES)])
        frames = self.fk_batch(samples)
        objects = {}
        for link in self.collision_links:
            parts = []
            for k, g in enumerate(self.geometry[link]):
                v, f = self.hull(link, k)
                parts.append((fcl.Convex(v, len(f), np.hstack([np.full((len(f), 1), 3), f]).ravel()), g.origin))
            objects[link] = parts
        candidates = [
            frozenset((a, b))
            for i, a in enumerate(self.collision_links)
            for b in self.collision_links[i + 1 :]
            if frozenset((a, b)) not in self.adjacent
        ]
        request = fcl.DistanceRequest()
        touching = set()
        for pair in candidates:
            a, b = sorted(pair)
            distances = (_link_distance(objects, f, self.link_index, a, b, request) for f in frames)
            if all(d <= ADJACENT_DISTANCE for d in distances):  # stops at the first sample apart
                touching.add(pair)
        return touching

    # -------------------------------------------------------------- geometry

    def hull(self, link: str, element: int = 0, padding: float = 0.0) -> tuple[np.ndarray, np.ndarray]:
        """Convex hull (vertices, triangles) of one collision element in the link frame.

        The element's own frame (URDF ``<collision><origin>``) is *not* applied: place the hull
        with ``fk(q)[link] @ geometry[link][element].origin``. With ``padding`` > 0 it is the
        :func:`offset_hull` (which contains the hull grown by ``padding``). Cached per model.
        """
        key = (link, element, float(padding))
        if key not in self._hulls:
            if padding > 0:
                self._hulls[key] = offset_hull(*self.hull(link, element), padding)
            else:
                self._hulls[key] = convex_hull(self.geometry[link][element].points())
        return self._hulls[key]

    # -------------------------------------------------------------- sampling

    def sample(self, rng: np.random.Generator, n: int | None = None) -> np.ndarray:
        """Uniform configuration(s) within the joint limits: (7,) or (n, 7)."""
        size = (len(self.lower),) if n is None else (n, len(self.lower))
        return rng.uniform(self.lower, self.upper, size=size)

    def within_limits_all(self, Q: np.ndarray) -> bool:
        """True when every row of ``Q`` (N x dof) is within the joint limits (no tolerance)."""
        return bool((Q >= self.lower).all() and (Q <= self.upper).all())

    def within_limits(self, q: np.ndarray, tol: float = 1e-9) -> bool:
        q = np.asarray(q, dtype=float)
        return bool(np.all(q >= self.lower - tol) and np.all(q <= self.upper + tol))

    # -------------------------------------------------------------- forward kinematics

    def _moving_frames(self, Q: np.ndarray) -> np.ndarray:
        """(N, 1 + J, 4, 4): the world (identity) then each moving joint frame, in chain order."""
        kin = self._kin
        angles = Q[:, kin.joint_qi]
        s = np.sin(angles)[:, :, None, None]
        c = np.cos(angles)[:, :, None, None]
        local = kin.abc[0] + s * kin.abc[1] + (1.0 - c) * kin.abc[2]  # (N, J, 4, 4)
        out = np.empty((len(Q), len(kin.joint_anchor) + 1, 4, 4))
        out[:, 0] = np.eye(4)
        for k, a in enumerate(kin.joint_anchor):  # J products: the chain is inherently sequential
            out[:, k + 1] = local[:, k] if a == 0 else out[:, a] @ local[:, k]
        return out

    def _as_batch(self, Q: np.ndarray) -> np.ndarray:
        Q = np.asarray(Q, dtype=float)
        if Q.ndim != 2 or Q.shape[1] != len(self.arm_joints):
            raise ValueError(f"expected configurations of shape (N, {len(self.arm_joints)}), got {Q.shape}")
        return Q

    def fk_batch(self, Q: np.ndarray) -> np.ndarray:
        """(N, len(links), 4, 4) world transforms of every link (and ``tcp``) for N configurations.

        The link axis follows :attr:`links` (:attr:`link_index` maps names to it).
        """
        moving = self._moving_frames(self._as_batch(Q))
        return moving[:, self._kin.frame_anchor] @ self._kin.frame_offset

    def fk_array(self, q) -> np.ndarray:
        """(len(links), 4, 4) world transforms at one configuration: ``fk_batch`` without the
        batch axis, on 2-D arrays (about half the numpy call overhead for a single q)."""
        kin = self._kin
        angles = np.asarray(q, dtype=float)[kin.joint_qi]
        s, c = np.sin(angles)[:, None, None], np.cos(angles)[:, None, None]
        local = kin.abc[0] + s * kin.abc[1] + (1.0 - c) * kin.abc[2]  # (J, 4, 4)
        moving = np.empty((len(kin.joint_anchor) + 1, 4, 4))
        moving[0] = np.eye(4)
        for k, a in enumerate(kin.joint_anchor):
            moving[k + 1] = local[k] if a == 0 else moving[a] @ local[k]
        return moving[kin.frame_anchor] @ kin.frame_offset

    def fk(self, q) -> dict[str, np.ndarray]:
        """World transform (4x4) of every link and of ``tcp`` at configuration ``q``."""
        return dict(zip(self.links, self.fk_array(q)))

    def tcp_batch(self, Q: np.ndarray) -> np.ndarray:
        """(N, 4, 4) tcp transforms."""
        moving = self._moving_frames(self._as_batch(Q))
        return moving[:, self._kin.frame_anchor[self._tcp]] @ self._kin.frame_offset[self._tcp]

    def tcp(self, q) -> np.ndarray:
        """The 4x4 tcp transform at ``q``."""
        return self.tcp_batch(np.asarray(q, dtype=float)[None])[0]

    def jacobian_batch(self, Q: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """(N, 6, 7) geometric tcp Jacobians ``[v; w]`` and the (N, 4, 4) tcp transforms."""
        Q = self._as_batch(Q)
        moving = self._moving_frames(Q)
        tcp = moving[:, self._kin.frame_anchor[self._tcp]] @ self._kin.frame_offset[self._tcp]
        jac = np.zeros((len(Q), 6, len(self.arm_joints)))
        for k, qi, axis in self._tcp_joints:
            frame = moving[:, k + 1]
            # A revolute joint turns its frame about the axis expressed in that frame.
            w = frame[:, :3, :3] @ axis
            r = tcp[:, :3, 3] - frame[:, :3, 3]
            # w x r written out: np.cross costs ~10x more in its axis handling at this size.
            jac[:, 0, qi] = w[:, 1] * r[:, 2] - w[:, 2] * r[:, 1]
            jac[:, 1, qi] = w[:, 2] * r[:, 0] - w[:, 0] * r[:, 2]
            jac[:, 2, qi] = w[:, 0] * r[:, 1] - w[:, 1] * r[:, 0]
            jac[:, 3:, qi] = w
        return jac, tcp

    def jacobian(self, q) -> np.ndarray:
        """(6, 7) geometric Jacobian of the tcp at ``q``: rows (vx, vy, vz, wx, wy, wz), world frame."""
        return self.jacobian_batch(np.asarray(q, dtype=float)[None])[0][0]

    def upstream_joints(self, link: str) -> np.ndarray:
        """(dof,) booleans: the arm joints on the chain from the root to ``link`` (those that move it)."""
        out = np.zeros(len(self.arm_joints), dtype=bool)
        for i in self._chain(self.link_index[link]):
            if self._frames[i].qi >= 0:
                out[self._frames[i].qi] = True
        return out

    def joint_radii(self, link: str, points: np.ndarray) -> np.ndarray:
        """(dof,) per arm joint, a bound on the distance from that joint's axis of ``points``
        (P x 3, in ``link``'s frame) at every configuration; 0 for joints that do not move them.

        Turning joint ``i`` alone by ``dq`` moves a point at distance ``r`` from its axis along
        an arc of length ``r |dq|``. Changing the joints one at a time, and since the bound holds
        at every configuration, every point moves at most ``sum_i radii_i |q'_i - q_i|`` (the
        triangle inequality) between ``q`` and ``q'``, and so does every point of the points'
        convex hull (distance to a line and to a point are convex: the maximum is at a point).
        The bound itself: in joint ``i``'s frame the next moving joint's origin ``o`` is fixed, so
        the distance of ``o`` from the axis is exact; beyond it, the distance of a point from
        ``o`` is at most the sum of the lengths of the (fixed) translations between the moving
        joints' origins down the chain plus the point's distance from the last one's origin
        (rotations preserve lengths). Points rigid with joint ``i``'s frame are measured exactly.
        """
        points = np.asarray(points, dtype=float).reshape(-1, 3)
        chain = self._chain(self.link_index[link])
        out = np.zeros(len(self.arm_joints))
        for k, i in enumerate(chain):
            frame = self._frames[i]
            if frame.qi >= 0:
                out[frame.qi] = self._axis_distance_bound(frame.axis, chain[k + 1 :], points)
        return out

    def _axis_distance_bound(self, axis: np.ndarray, after: list[int], points: np.ndarray) -> float:
        """Bound on the distance from ``axis`` (through the frame origin) of ``points`` carried by
        the frames ``after`` (indices, down the chain); see :meth:`joint_radii`."""
        fixed = np.eye(4)
        for k, i in enumerate(after):
            fixed = fixed @ self._frames[i].origin
            if self._frames[i].qi >= 0:  # a joint turns about this origin: fixed in our frame
                o = fixed[:3, 3]
                return float(np.linalg.norm(o - (o @ axis) * axis)) + self._origin_distance_bound(after[k + 1 :], points)
        x = points @ fixed[:3, :3].T + fixed[:3, 3]
        return float(np.linalg.norm(x - np.outer(x @ axis, axis), axis=1).max())

    def _origin_distance_bound(self, after: list[int], points: np.ndarray) -> float:
        """Bound on the distance from the frame origin of ``points`` carried by the frames ``after``."""
        fixed = np.eye(4)
        for k, i in enumerate(after):
            fixed = fixed @ self._frames[i].origin
            if self._frames[i].qi >= 0:
                return float(np.linalg.norm(fixed[:3, 3])) + self._origin_distance_bound(after[k + 1 :], points)
        return float(np.linalg.norm(points @ fixed[:3, :3].T + fixed[:3, 3], axis=1).max())

    def reach(self) -> tuple[np.ndarray, float]:
        """A point fixed in the world and an upper bound on the tcp's distance from it.

        The point is the first arm joint's frame origin (that joint only turns frames about
        it); the bound sums the lengths of the constant translations after it on the tcp chain
        (triangle inequality). IK uses it to reject far targets without iterating.
        """
        chain = self._chain(self._tcp)
        first = next(k for k, i in enumerate(chain) if self._frames[i].qi >= 0)
        anchor = self.fk_batch(np.zeros((1, len(self.arm_joints))))[0, chain[first], :3, 3]
        bound = sum(float(np.linalg.norm(self._frames[i].origin[:3, 3])) for i in chain[first + 1 :])
        return anchor, bound


def _link_distance(objects, frames: np.ndarray, index: dict[str, int], a: str, b: str, request) -> float:
    """Minimum FCL distance between links ``a`` and ``b`` given one configuration's frames."""
    import fcl

    best = math.inf
    for geom_a, origin_a in objects[a]:
        ta = frames[index[a]] @ origin_a
        oa = fcl.CollisionObject(geom_a, fcl.Transform(ta[:3, :3], ta[:3, 3]))
        for geom_b, origin_b in objects[b]:
            tb = frames[index[b]] @ origin_b
            ob = fcl.CollisionObject(geom_b, fcl.Transform(tb[:3, :3], tb[:3, 3]))
            d = fcl.distance(oa, ob, request, fcl.DistanceResult())
            best = min(best, d if d >= 0 else 0.0)  # FCL returns -1 when the pair overlaps
    return best


@lru_cache(maxsize=16)
def _load_cached(urdf: str, base: Pose) -> RobotModel:
    return RobotModel(urdf, base)
