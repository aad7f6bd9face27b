"""Collision checking of the robot (and the object it holds) against a scene, with python-fcl.

Geometry:

- Robot links are the **convex hulls** of their URDF collision meshes, as ``fcl.Convex`` solids.
  PyBullet does the same with ``.obj`` collision meshes (one hull per mesh), so the two
  checkers see the same solids; a hull is also a solid, so a body fully inside a link is a
  collision (a triangle-soup BVH would miss it). The hulls are built once per
  :class:`~tamp.geometry.robot.RobotModel` (and padding) and shared by every world.
- ``padding`` (m) grows the robot and the held object: a pair is in contact when its exact
  solids are closer than the sum of their paddings (a link against a body: ``padding``;
  two links: ``2 * self_padding``, which defaults to ``padding``; the wrist links are within a
  few centimetres of each other, so a large safety padding wants ``self_padding=0``), i.e.
  the solids' Minkowski sums with a ball. Evaluated as:
  offset hulls that contain the grown solids are tested first (most pairs end there), then
  the exact solids, then, for a pair that is apart but near, the exact distance.
  PyBullet sweeps URDF hulls by a 1 mm margin (:data:`PYBULLET_MARGIN`), so
  ``padding=PYBULLET_MARGIN`` reproduces its robot geometry.
- Distances are measured between the hulls' surfaces as triangle BVHs once the solids are
  known to be apart (FCL's convex-convex distance is off by up to ~5e-5 m).
- Scene bodies are :func:`tamp.geometry.shapes.body_objects`'s objects; the held body
  (``scene.held``) is removed from the environment and rides on the tcp at
  ``grasp.hand_to_object``.

Pairs checked:

- every robot part (links and held object) against every environment body, except a robot
  link that no joint moves (the Panda's ``panda_link0``) against a fixed body it already
  touches when the world is built (the table it stands on): that contact is the mounting,
  not a collision, and it is the same at every configuration;
- with ``self_collision``: link pairs not in ``robot.adjacent``, and the held object against
  every link except the tcp's link and the links rigidly below it (hand and fingers, which
  grip it).

Speed. The broadphase is numpy, over every configuration of a batch at once: one ``fk_batch``
call, world AABBs of every robot part tested against the static environment's and each
other's, then (for batches) a separating-axis test of oriented boxes on the survivors. Only
the pairs left reach FCL's narrowphase, and a part's FCL transform is set only when a pair
needs it. On the benchmark scene (``benchmarks/geometry_collision.py``) that ran about 45,000
checks/s batched; the same pairs through FCL's ``DynamicAABBTreeCollisionManager`` (robot
manager against environment manager, each candidate a Python callback, self pairs pairwise)
ran about 15,000/s. The environment's manager serves :meth:`CollisionWorld.body_contacts`.

Self pairs two joints apart or fewer (the Panda's wrist: link5 against link7, hand and fingers)
have oriented boxes that overlap almost everywhere; for them a table over those joints
(:func:`self_pair_tables`, built once per robot model, ~0.3 s for the Panda) bounds the distance
from below per 0.1 rad cell, and a pair its table proves apart skips the narrowphase (within
the joint limits only; outside them nothing is skipped). On the motion benchmark's paths that
cut ``check_batch``'s cost per state by ~40 % (13.5 -> 7.7 us batched, 270 -> 180 us for a
call of 10 states).
"""

from __future__ import annotations

import math
import weakref
from dataclasses import dataclass, field

import fcl
import numpy as np

from tamp.errors import TampError
from tamp.geometry.robot import TCP, RobotModel
from tamp.geometry.urdf import resolve_urdf
from tamp.geometry.scene import Body, Box, Compound, Cylinder, Mesh, Scene, Shape, Sphere
from tamp.geometry.shapes import body_objects, fcl_geometries, fcl_transform, load_mesh, penetration

__all__ = ["PYBULLET_MARGIN", "Contact", "CollisionWorld", "held_name"]

PYBULLET_MARGIN = 0.001  # m: Bullet's collision margin on URDF convex hulls (gUrdfDefaultCollisionMargin)
MOUNT_TOLERANCE = 1e-3  # m: a static link this close to a fixed body stands on it
TOUCH_TOLERANCE = 1e-4  # m: body_contacts ignores touching within this depth


@dataclass(frozen=True)
class Contact:
    """Two named things in contact: links (``panda_link5``), bodies (``rack``) or ``held:<body>``.

    ``a`` is the robot side (a link or the held object). ``distance`` is optional: the
    collision queries leave it None.
    """

    a: str
    b: str
    distance: float | None = None


def held_name(body: str) -> str:
    """How contacts name a held body."""
    return f"held:{body}"


# ---------------------------------------------------------------------- geometry tables


@dataclass(frozen=True, eq=False)
class _RobotGeometry:
    """FCL solids of a robot's links, with local boxes for the numpy broadphase (shared)."""

    links: list[str]  # owner link of each part
    frames: np.ndarray  # (R,) index into robot.links of each part's link
    geoms: list  # fcl geometries: the hulls, or with padding their offsets (which contain the grown hulls)
    exact: list  # the unpadded hulls (the same objects as ``geoms`` without padding)
    meshes: list  # the unpadded hulls as triangle BVHs: FCL's distance for them is exact
    local: np.ndarray  # (R, 4, 4) part frame in the link frame
    centre: np.ndarray  # (R, 3) bounding-box centre in the link frame
    half: np.ndarray  # (R, 3) bounding-box half extents, in the part frame
    rot: np.ndarray  # (R, 3, 3) part frame rotation in the link frame (for the box axes)


_ROBOT_GEOMETRY: "weakref.WeakKeyDictionary[RobotModel, dict[float, _RobotGeometry]]" = weakref.WeakKeyDictionary()


def _convex(vertices: np.ndarray, faces: np.ndarray) -> fcl.Convex:
    return fcl.Convex(vertices, len(faces), np.hstack([np.full((len(faces), 1), 3), faces]).ravel())


def _bvh(vertices: np.ndarray, faces: np.ndarray) -> fcl.BVHModel:
    """A hull's surface as a triangle BVH, for distances only.

    FCL's convex-convex distance (libccd GJK) is off by up to ~5e-5 m near contact and more
    far away; triangle distances are exact. A surface has no inside, so it is only asked once
    the solid (``fcl.Convex``) collision test has said the pair is apart.
    """
    model = fcl.BVHModel()
    model.beginModel(len(vertices), len(faces))
    model.addSubModel(np.asarray(vertices, dtype=float), np.asarray(faces, dtype=np.int64))
    model.endModel()
    return model


def robot_geometry(robot: RobotModel, padding: float = 0.0) -> _RobotGeometry:
    """The robot's FCL link solids (convex hulls; offset by ``padding``), built once per model."""
    per_model = _ROBOT_GEOMETRY.setdefault(robot, {})
    if padding not in per_model:
        exact = robot_geometry(robot, 0.0).geoms if padding > 0 else None
        links, frames, geoms, meshes, local, centre, half, rot = [], [], [], [], [], [], [], []
        for link in robot.collision_links:
            for k, element in enumerate(robot.geometry[link]):
                v, f = robot.hull(link, k, padding)
                lo, hi = v.min(axis=0), v.max(axis=0)
                links.append(link)
                frames.append(robot.link_index[link])
                geoms.append(_convex(v, f))
                meshes.append(_bvh(*robot.hull(link, k)))
                local.append(element.origin)
                rot.append(element.origin[:3, :3])
                centre.append(element.origin[:3, :3] @ ((lo + hi) / 2) + element.origin[:3, 3])
                half.append((hi - lo) / 2)
        per_model[padding] = _RobotGeometry(
            links, np.array(frames), geoms, exact or geoms, meshes,
            np.array(local), np.array(centre), np.array(half), np.array(rot),
        )
    return per_model[padding]


#: Cell width (rad) of the self-pair clearance tables (:func:`self_pair_tables`).
SELF_TABLE_STEP = 0.1
#: The tables are first computed on cells this many times wider per joint; fine cells are
#: computed only inside coarse ones with a bound below COARSE_KEEP (m).
COARSE_CELLS = 4
COARSE_KEEP = 0.01


@dataclass(frozen=True, eq=False)
class _SelfTable:
    """Lower bounds on one link-part pair's distance over a grid of the joints between them."""

    joints: tuple[int, int]  # the (one or two) arm joints the pair's relative pose depends on
    lower: np.ndarray  # (2,) grid origin (the joints' lower limits)
    width: np.ndarray  # (2,) cell widths
    shape: tuple[int, int]  # cells per joint
    bound: np.ndarray  # (cells,) row-major: the distance lower bound anywhere in the cell


_SELF_TABLES: "weakref.WeakKeyDictionary[RobotModel, dict[tuple[int, int], _SelfTable]]" = weakref.WeakKeyDictionary()


def self_pair_tables(robot: RobotModel, radii: np.ndarray, pairs: list[tuple[int, int]]) -> dict[tuple[int, int], _SelfTable]:
    """Per link-part pair (indices into the robot geometry's parts) whose relative pose depends
    on at most two arm joints, a table of distance lower bounds over those joints' limits.

    ``radii`` (len(pairs), dof) are the pairs' relative motion radii (see
    :meth:`CollisionWorld.pair_radii`): a pair's distance depends only on the joints with a
    non-zero radius (the others move both parts rigidly), and changes by at most
    ``radii . |dq|``. So in a cell of widths ``w`` around a centre ``c`` the distance is at least
    ``d(c) - radii . w / 2``. ``d(c)`` is bounded from below by the parts' separation along
    GJK's witness direction ``n``: ``min(n . B) - max(n . A)`` over the hull vertices, which
    holds for any unit ``n`` (so GJK's own rounding cannot make it unsound) and equals the
    distance when GJK converged. Built once per robot model (a few thousand FCL calls).
    """
    cache = _SELF_TABLES.setdefault(robot, {})
    g = robot_geometry(robot, 0.0)
    for (a, b), r in zip(pairs, radii):
        joints = np.flatnonzero(r > 0)
        if (a, b) in cache or not 1 <= len(joints) <= 2:
            continue
        j = (int(joints[0]), int(joints[-1]))
        lower = robot.lower[list(j)]
        span = robot.upper[list(j)] - lower
        shape = (math.ceil(span[0] / SELF_TABLE_STEP), math.ceil(span[1] / SELF_TABLE_STEP) if len(joints) == 2 else 1)
        width = span / np.array(shape)
        if len(joints) == 1:
            width[1] = math.inf  # one joint: a single column (the second index is always 0)
        cells = np.stack(np.meshgrid(np.arange(shape[0]), np.arange(shape[1]), indexing="ij")).reshape(2, -1)
        # Coarse cells (COARSE_CELLS x COARSE_CELLS fine ones) first: a fine cell inside a coarse
        # one proven well apart takes its bound (a bound on a cell holds on its parts).
        coarse = cells // np.array([[COARSE_CELLS], [COARSE_CELLS if len(joints) == 2 else 1]])
        c_index, c_inverse = np.unique(coarse, axis=1, return_inverse=True)
        c_width = width * np.array([COARSE_CELLS, COARSE_CELLS if len(joints) == 2 else 1])
        bound = _cell_bounds(robot, g, a, b, r, j, len(joints), lower, c_width, c_index)[c_inverse.ravel()]
        fine = np.flatnonzero(bound <= COARSE_KEEP)
        bound[fine] = _cell_bounds(robot, g, a, b, r, j, len(joints), lower, width, cells[:, fine])
        cache[(a, b)] = _SelfTable(j, lower, width, shape, bound)
    return {pair: cache[pair] for pair in pairs if pair in cache}


def _cell_bounds(
    robot: RobotModel, g: _RobotGeometry, a: int, b: int, r: np.ndarray, j: tuple[int, int], n_joints: int,
    lower: np.ndarray, width: np.ndarray, cells: np.ndarray,
) -> np.ndarray:
    """Lower bounds on parts ``a`` and ``b``'s distance in grid cells ``cells`` (2, C) of
    ``width`` from ``lower`` over joints ``j`` (see :func:`self_pair_tables`)."""
    q = np.tile((robot.lower + robot.upper) / 2, (cells.shape[1], 1))  # other joints: any value
    q[:, j[0]] = lower[0] + width[0] * (cells[0] + 0.5)
    if n_joints == 2:
        q[:, j[1]] = lower[1] + width[1] * (cells[1] + 0.5)
    frames = robot.fk_batch(q)
    ta, tb = frames[:, g.frames[a]] @ g.local[a], frames[:, g.frames[b]] @ g.local[b]
    oa, ob = fcl.CollisionObject(g.exact[a], fcl.Transform()), fcl.CollisionObject(g.exact[b], fcl.Transform())
    request = fcl.DistanceRequest(enable_nearest_points=True)
    direction = np.zeros((len(q), 3))
    for n in range(len(q)):
        _posed(oa, ta[n])
        _posed(ob, tb[n])
        result = fcl.DistanceResult()
        if fcl.distance(oa, ob, request, result) > 0:
            direction[n] = result.nearest_points[1] - result.nearest_points[0]
    norm = np.linalg.norm(direction, axis=1)
    unit = direction / np.where(norm > 0, norm, 1.0)[:, None]
    va = robot.hull(g.links[a], g.links[:a].count(g.links[a]))[0]
    vb = robot.hull(g.links[b], g.links[:b].count(g.links[b]))[0]
    # Support of each hull along the unit direction: (rotation^T n) . v + translation . n.
    sa = np.einsum("nij,ni->nj", ta[:, :3, :3], unit) @ va.T + np.einsum("ni,ni->n", ta[:, :3, 3], unit)[:, None]
    sb = np.einsum("nij,ni->nj", tb[:, :3, :3], unit) @ vb.T + np.einsum("ni,ni->n", tb[:, :3, 3], unit)[:, None]
    gap = np.where(norm > 0, np.maximum(sb.min(axis=1) - sa.max(axis=1), 0.0), 0.0)  # touching: no bound
    joints = [j[0]] if n_joints == 1 else list(j)
    return gap - float(r[joints] @ (width[:n_joints] / 2))


def _shape_boxes(shape: Shape) -> list[tuple[np.ndarray, np.ndarray]]:
    """(centre, half extents) in each FCL geometry's own frame, in ``fcl_geometries`` order."""
    if isinstance(shape, Box):
        return [(np.zeros(3), np.array(shape.size) / 2)]
    if isinstance(shape, Cylinder):
        return [(np.zeros(3), np.array([shape.radius, shape.radius, shape.height / 2]))]
    if isinstance(shape, Sphere):
        return [(np.zeros(3), np.full(3, shape.radius))]
    if isinstance(shape, Mesh):
        lo, hi = load_mesh(shape.path, shape.scale).bounds
        return [((lo + hi) / 2, (hi - lo) / 2)]
    if isinstance(shape, Compound):
        return [box for part, _ in shape.parts for box in _shape_boxes(part)]
    raise TypeError(f"not a shape: {shape!r}")


def _padded(geom, padding: float):
    """A primitive containing ``geom`` grown by ``padding`` (sharp-edged), or None for meshes."""
    if padding <= 0:
        return geom
    if isinstance(geom, fcl.Box):
        return fcl.Box(*(np.asarray(geom.side) + 2 * padding))
    if isinstance(geom, fcl.Sphere):
        return fcl.Sphere(geom.radius + padding)
    if isinstance(geom, fcl.Cylinder):
        return fcl.Cylinder(geom.radius + padding, geom.length + 2 * padding)
    return None  # a mesh: no cheap container; its pairs go straight to the exact test


def _world_boxes(centre: np.ndarray, half: np.ndarray, rot: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """AABB corners of oriented boxes: centres (..., 3), half extents (..., 3), rotations (..., 3, 3)."""
    extent = np.einsum("...ij,...j->...i", np.abs(rot), half)
    return centre - extent, centre + extent


def _separated(
    ca: np.ndarray, ra: np.ndarray, ha: np.ndarray, cb: np.ndarray, rb: np.ndarray, hb: np.ndarray
) -> np.ndarray:
    """(K,) True where oriented boxes a and b are certainly disjoint.

    Boxes: centres (K, 3), rotations (K, 3, 3) whose columns are the box axes, half extents
    (K, 3). The separating-axis test on the six face normals only: the nine edge-edge axes
    would reject about 4 % more pairs here but triple the cost. Never reports overlapping
    boxes as disjoint, so the narrowphase still decides every pair that matters.
    """
    r = np.swapaxes(ra, 1, 2) @ rb  # b's axes in a's frame
    t = np.einsum("kji,kj->ki", ra, cb - ca)  # b's centre in a's frame
    abs_r = np.abs(r) + 1e-9  # slack: rounding must not separate boxes that just touch
    sep = np.any(np.abs(t) > ha + np.einsum("kij,kj->ki", abs_r, hb), axis=1)
    sep |= np.any(np.abs(np.einsum("ki,kij->kj", t, r)) > np.einsum("ki,kij->kj", ha, abs_r) + hb, axis=1)
    return sep


@dataclass(eq=False)
class _Environment:
    """The static scene bodies as FCL objects with their bounding boxes (exact for boxes).

    The objects are what :func:`tamp.geometry.shapes.body_objects` makes (``fcl_geometries``
    placed with ``fcl_transform``); they are built here from those two pieces so that the
    geometries are at hand to name the FCL manager's results.
    """

    names: list[str]  # owner body of each part
    objects: list[fcl.CollisionObject]
    local: np.ndarray  # (E, 4, 4) part frame in its body frame
    box_centre: np.ndarray  # (E, 3) box centre in the part frame
    half: np.ndarray  # (E, 3)
    parts: dict[str, list[int]]  # body name -> its part indices
    manager: fcl.DynamicAABBTreeCollisionManager
    by_geometry: dict[int, str]  # id(fcl geometry) -> body name
    centre: np.ndarray = field(default_factory=lambda: np.zeros((0, 3)))  # (E, 3) world box centres
    rot: np.ndarray = field(default_factory=lambda: np.zeros((0, 3, 3)))  # (E, 3, 3) world box axes
    lo: np.ndarray = field(default_factory=lambda: np.zeros((0, 3)))  # (E, 3) world AABB
    hi: np.ndarray = field(default_factory=lambda: np.zeros((0, 3)))

    def place(self, bodies: dict[str, Body]) -> None:
        """Move every part to its body's pose (objects, boxes and the manager)."""
        world = np.array([bodies[name].pose.matrix() for name in self.names]).reshape(-1, 4, 4) @ self.local
        for obj, t in zip(self.objects, world):
            obj.setTransform(fcl_transform(t))
        self.rot = world[:, :3, :3]
        self.centre = np.einsum("eij,ej->ei", self.rot, self.box_centre) + world[:, :3, 3]
        self.lo, self.hi = _world_boxes(self.centre, self.half, self.rot)
        self.manager.update()


def _environment(bodies: list[Body]) -> _Environment:
    names, objects, local, box_centre, half = [], [], [], [], []
    parts: dict[str, list[int]] = {}
    by_geometry: dict[int, str] = {}
    for body in bodies:
        for (geom, pose), (c, h) in zip(fcl_geometries(body.shape), _shape_boxes(body.shape), strict=True):
            parts.setdefault(body.name, []).append(len(names))
            names.append(body.name)
            objects.append(fcl.CollisionObject(geom, fcl_transform(body.pose.matrix() @ pose.matrix())))
            local.append(pose.matrix())
            box_centre.append(c)
            half.append(h)
            by_geometry[id(geom)] = body.name
    manager = fcl.DynamicAABBTreeCollisionManager()
    manager.registerObjects(objects)
    manager.setup()
    env = _Environment(
        names,
        objects,
        np.array(local, dtype=float).reshape(-1, 4, 4),
        np.array(box_centre, dtype=float).reshape(-1, 3),
        np.array(half, dtype=float).reshape(-1, 3),
        parts,
        manager,
        by_geometry,
    )
    env.place({b.name: b for b in bodies})
    return env


def _posed(obj: fcl.CollisionObject, t: np.ndarray) -> fcl.CollisionObject:
    obj.setRotation(t[:3, :3])
    obj.setTranslation(t[:3, 3])
    return obj


def _gap(solid_a, surface_a, solid_b, request: fcl.CollisionRequest, surface_b=None) -> float:
    """Distance between two solids, 0.0 when they touch or overlap.

    The solid test first (it sees containment); then the exact distance between the
    surfaces (``surface_*``: BVHs of hulls, or primitives, which are their own surfaces).
    """
    if fcl.collide(solid_a, solid_b, request, fcl.CollisionResult()):
        return 0.0
    surface_b = solid_b if surface_b is None else surface_b
    d = fcl.distance(surface_a, surface_b, fcl.DistanceRequest(), fcl.DistanceResult())
    return max(d, 0.0)


def _same_layout(a: Scene, b: Scene) -> bool:
    """Same body names, shapes and fixed/movable flags (poses may differ)."""
    return a.bodies.keys() == b.bodies.keys() and all(
        a.bodies[n].shape == b.bodies[n].shape and a.bodies[n].movable == b.bodies[n].movable for n in a.bodies
    )


@dataclass(eq=False)
class _Moving:
    """The parts that move with q: link solids, then the held object's, with broadphase boxes."""

    names: list[str]
    objects: list[fcl.CollisionObject]  # the broadphase-level solids (offset when padded)
    exact: list[fcl.CollisionObject]  # the unpadded solids (the same objects without padding)
    meshes: list[fcl.CollisionObject]  # what distances are measured on (hull BVHs, held primitives)
    frame: np.ndarray  # (M,) index into robot.links of the frame each part rides on
    local: np.ndarray  # (M, 4, 4) part frame in that frame
    centre: np.ndarray  # (M, 3) box centre in that frame
    rot: np.ndarray  # (M, 3, 3) box axes in that frame
    half: np.ndarray  # (M, 3)
    exact_only: set[int] = field(default_factory=set)  # parts without a padded container


# ---------------------------------------------------------------------- the world


class CollisionWorld:
    """Collision queries for one robot model in one scene (see the module docstring).

    ``set_scene`` moves bodies or changes the held object without rebuilding the robot's
    geometry. Queries take arm configurations: length-7 sequences, or (N, 7) arrays for
    :meth:`check_batch`.
    """

    # Below this many AABB-overlapping pairs the oriented-box test costs more (numpy call
    # overhead) than the FCL calls it would save.
    SAT_MIN_PAIRS = 24

    def __init__(
        self,
        robot: RobotModel,
        scene: Scene,
        self_collision: bool = True,
        padding: float = 0.0,
        self_padding: float | None = None,
    ) -> None:
        self.robot = robot
        self.self_collision = self_collision
        self.padding = float(padding)
        # Links' padding against each other (and the held object); at most ``padding``, so the
        # offset hulls built for ``padding`` still contain what the self test needs.
        self.self_padding = self.padding if self_padding is None else float(self_padding)
        if not 0.0 <= self.self_padding <= self.padding:
            raise ValueError(f"self_padding must be within [0, padding={self.padding}], got {self.self_padding}")
        self._geometry = robot_geometry(robot, self.padding)
        # One FCL object per link part, made once; only their transforms change afterwards.
        g = self._geometry
        self._link_objects = [fcl.CollisionObject(geom, fcl.Transform()) for geom in g.geoms]
        self._link_exact = (
            [fcl.CollisionObject(geom, fcl.Transform()) for geom in g.exact] if self.padding > 0 else self._link_objects
        )
        self._link_meshes = [fcl.CollisionObject(geom, fcl.Transform()) for geom in g.meshes]
        self._request = fcl.CollisionRequest()
        self._distance_request = fcl.DistanceRequest()
        self.scene: Scene | None = None
        self.set_scene(scene)

    # -------------------------------------------------------------- scene

    def set_scene(self, scene: Scene) -> None:
        """Use ``scene``'s bodies and held object (the robot model stays the same).

        The environment is rebuilt only when the bodies or the held object changed.
        """
        self._check_robot(scene)
        held = scene.held.body if scene.held is not None else None
        if held is not None and held not in scene.bodies:
            raise TampError(f"held object {held!r} is not a body of the scene")
        previous, self.scene = self.scene, scene
        if previous is not None and previous.held == scene.held and _same_layout(previous, scene):
            if previous.bodies != scene.bodies:  # only poses changed: move, do not rebuild
                self._env.place(scene.bodies)
                if any(previous.bodies[n].pose != b.pose for n, b in scene.bodies.items() if not b.movable):
                    self._build_pairs(scene)  # a fixed body moved: the mounting may differ
            return
        self._env = _environment([b for name, b in scene.bodies.items() if name != held])
        self._moving = self._moving_parts(scene)
        self._build_pairs(scene)

    def _check_robot(self, scene: Scene) -> None:
        if resolve_urdf(scene.robot.urdf) != self.robot.urdf or scene.robot.base != self.robot.base:
            raise TampError(
                f"scene robot ({scene.robot.urdf} at {scene.robot.base}) is not the model "
                f"({self.robot.urdf} at {self.robot.base})"
            )

    def _moving_parts(self, scene: Scene) -> _Moving:
        """Link parts, then the held body's parts riding on the tcp at ``hand_to_object``."""
        g = self._geometry
        mv = _Moving(
            list(g.links), list(self._link_objects), list(self._link_exact), list(self._link_meshes),
            list(g.frames), list(g.local), list(g.centre), list(g.rot), list(g.half),
        )
        if scene.held is not None:
            self._add_held(mv, scene.bodies[scene.held.body], scene.held.hand_to_object.matrix())
        for name in ("frame", "local", "centre", "rot", "half"):
            setattr(mv, name, np.array(getattr(mv, name)))
        self._moving_identity = bool(np.allclose(mv.local, np.eye(4)) and np.allclose(mv.rot, np.eye(3)))
        return mv

    def _add_held(self, mv: _Moving, body: Body, grasp: np.ndarray) -> None:
        """Append the held body's FCL parts (grown by the padding) to the moving parts."""
        for (geom, pose), (c, h) in zip(fcl_geometries(body.shape), _shape_boxes(body.shape), strict=True):
            t = grasp @ pose.matrix()
            exact = fcl.CollisionObject(geom, fcl.Transform())
            outer = _padded(geom, self.padding)
            if outer is None:  # a mesh under padding: no cheap container, always the exact test
                mv.exact_only.add(len(mv.names))
            mv.names.append(held_name(body.name))
            mv.objects.append(exact if outer is geom or outer is None else fcl.CollisionObject(outer, fcl.Transform()))
            mv.exact.append(exact)
            mv.meshes.append(exact)  # primitives (and meshes) are their own surfaces
            mv.frame.append(self.robot.link_index[TCP])
            mv.local.append(t)
            mv.centre.append(t[:3, :3] @ c + t[:3, 3])
            mv.rot.append(t[:3, :3])
            mv.half.append(h + self.padding)

    # -------------------------------------------------------------- pair tables

    def _build_pairs(self, scene: Scene) -> None:
        """Index arrays of the part pairs to test (rules in the module docstring).

        Environment pairs (moving part, environment part) come first, then self pairs (two
        moving parts): a configuration's candidates are tried in that order.
        """
        g, robot, mv = self._geometry, self.robot, self._moving
        n_links = len(g.links)
        mounted = self._mounted_pairs(scene)
        env_pairs = [
            (i, e)
            for i in range(len(mv.names))
            for e in range(len(self._env.names))
            if (mv.names[i], self._env.names[e]) not in mounted
        ]
        self_pairs: list[tuple[int, int]] = []
        if self.self_collision:
            self_pairs = [
                (i, j)
                for i in range(n_links)
                for j in range(i + 1, n_links)
                if frozenset((g.links[i], g.links[j])) not in robot.adjacent and g.links[i] != g.links[j]
            ]
            gripping = self._gripping_links()
            held = range(n_links, len(mv.names))
            self_pairs += [(i, h) for h in held for i in range(n_links) if g.links[i] not in gripping]
        self._env_a = np.array([a for a, _ in env_pairs], dtype=np.int64)
        self._env_b = np.array([b for _, b in env_pairs], dtype=np.int64)
        # Dense (moving part, environment part) tables: the broadphase tests all of them at once.
        self._env_allowed = np.zeros((len(mv.names), len(self._env.names)), dtype=bool)
        self._env_allowed[self._env_a, self._env_b] = True
        self._env_id = np.full(self._env_allowed.shape, -1, dtype=np.int64)
        self._env_id[self._env_a, self._env_b] = np.arange(len(env_pairs))
        self._self_a = np.array([a for a, _ in self_pairs], dtype=np.int64)
        self._self_b = np.array([b for _, b in self_pairs], dtype=np.int64)
        # (moving part a, part b, b is an environment part), indexed by pair id.
        self._table = [(a, b, True) for a, b in env_pairs] + [(a, b, False) for a, b in self_pairs]
        # Pairs with a held mesh part under padding have no conservative first test.
        only = mv.exact_only
        self._always_exact = {
            k for k, (a, b, b_env) in enumerate(self._table) if a in only or (not b_env and b in only)
        }
        self._pair_names = [(mv.names[a], self._env.names[b]) for a, b in env_pairs]
        self._pair_names += [(mv.names[a], mv.names[b]) for a, b in self_pairs]
        self._radii: np.ndarray | None = None  # pair_radii, made on first use
        self._self_lookup()

    def _self_lookup(self) -> None:
        """Index arrays into :func:`self_pair_tables` per self pair (link parts only), so the
        broadphase can drop a self pair wherever its table proves it apart."""
        n_links, nE = len(self._geometry.links), len(self._env_a)
        pairs = [(int(a), int(b)) for a, b in zip(self._self_a, self._self_b) if b < n_links]
        tables = self_pair_tables(self.robot, self.pair_radii()[nE : nE + len(pairs)], pairs) if pairs else {}
        n = len(self._self_a)
        self._st_has = np.zeros(n, dtype=bool)
        self._st_joint = np.zeros((2, n), dtype=np.int64)
        self._st_lower = np.zeros((2, n))
        self._st_width = np.ones((2, n))
        self._st_shape = np.ones((2, n), dtype=np.int64)
        self._st_offset = np.zeros(n, dtype=np.int64)
        bounds = [np.zeros(1)]  # entry 0: a dummy, so out-of-table lookups index something
        for s, pair in enumerate(pairs):
            if pair not in tables:
                continue
            t = tables[pair]
            self._st_has[s] = True
            self._st_joint[:, s], self._st_lower[:, s], self._st_width[:, s] = t.joints, t.lower, t.width
            self._st_shape[:, s] = t.shape
            self._st_offset[s] = sum(len(b) for b in bounds)
            bounds.append(t.bound)
        self._st_bound = np.concatenate(bounds)
        # Self pairs some configuration within the limits may bring into contact: the others
        # are left out of a batch whose configurations are all within the limits.
        never = np.zeros(n, dtype=bool)
        for s in np.flatnonzero(self._st_has).tolist():
            size = int(self._st_shape[0, s] * self._st_shape[1, s])
            cells = self._st_bound[self._st_offset[s] : self._st_offset[s] + size]
            never[s] = bool((cells > 2 * self.self_padding + 1e-9).all())
        self._self_live = np.flatnonzero(~never)

    def _self_apart(self, Q: np.ndarray, n: np.ndarray, k: np.ndarray) -> np.ndarray:
        """(K,) True where self pair ``k`` (self-pair index) is proven apart at configuration
        ``Q[n]`` by its table: within the table's joint range and the cell's lower bound above the
        contact distance. Outside the joint limits nothing is proven."""
        has = self._st_has[k]
        if not has.any():
            return has
        j, lower, width, shape = self._st_joint[:, k], self._st_lower[:, k], self._st_width[:, k], self._st_shape[:, k]
        cell = np.floor((Q[n, j] - lower) / width).astype(np.int64)  # (2, K); one-joint tables: 0
        inside = has & ((cell >= 0) & (cell < shape)).all(axis=0)
        index = np.where(inside, self._st_offset[k] + cell[0] * shape[1] + cell[1], 0)
        return inside & (self._st_bound[index] > 2 * self.self_padding + 1e-9)

    def _gripping_links(self) -> set[str]:
        """The tcp's link and the links below it with no joint between (hand, fingers)."""
        robot = self.robot
        tcp_link = robot.parent_collision_link(TCP)

        def below(link: str | None) -> bool:
            while link is not None and link != tcp_link:
                link = robot.parent_collision_link(link)
            return link == tcp_link

        return {link for link in robot.collision_links if below(link) and robot.rigid_with(link, tcp_link)}

    def _mounted_pairs(self, scene: Scene) -> set[tuple[str, str]]:
        """(static link, fixed body) pairs already in contact: the robot standing on its table."""
        g, robot = self._geometry, self.robot
        frames = robot.fk_batch(np.zeros((1, len(robot.arm_joints))))[0]
        out = set()
        for i, link in enumerate(g.links):
            if not robot.is_static(link):
                continue
            tf = fcl_transform(frames[g.frames[i]] @ g.local[i])
            solid, surface = fcl.CollisionObject(g.exact[i], tf), fcl.CollisionObject(g.meshes[i], tf)
            for name, env_obj in zip(self._env.names, self._env.objects):
                if scene.bodies[name].movable:
                    continue
                if _gap(solid, surface, env_obj, self._request) <= self.padding + MOUNT_TOLERANCE:
                    out.add((link, name))
        return out

    def pairs(self) -> list[tuple[str, str]]:
        """The named pairs checked (robot link or held object first), environment pairs first.

        Another checker given exactly these pairs answers the same question (the benchmark's
        PyBullet baseline does).
        """
        return list(dict.fromkeys(self._pair_names))

    # -------------------------------------------------------------- broadphase

    def _boxes(self, frames: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
        """Moving parts' world transforms (N, M, 4, 4) and boxes: centres (N, M, 3), axes
        (N, M, 3, 3), and AABB corners lo, hi laid out (3, N, M) so each axis is contiguous."""
        mv = self._moving
        carrier = frames[:, mv.frame]  # (N, M, 4, 4)
        rot = carrier[..., :3, :3]
        if self._moving_identity:  # the Panda's link geometry sits at the link frames
            world, box_rot = carrier, rot
        else:
            world, box_rot = carrier @ mv.local, rot @ mv.rot
        # matmul, not einsum: at a few configurations numpy's call overhead is the cost.
        centre = (rot @ mv.centre[:, :, None])[..., 0] + carrier[..., :3, 3]
        extent = (np.abs(box_rot) @ mv.half[:, :, None])[..., 0].transpose(2, 0, 1)
        centre_t = centre.transpose(2, 0, 1)
        return world, centre, box_rot, centre_t - extent, centre_t + extent

    def _broadphase(self, frames: np.ndarray, Q: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """World transforms of the moving parts and the candidate (configuration, pair id) rows.

        AABB overlap over every pair of every configuration first, then (when there are
        enough survivors to pay for it) the oriented-box test on the survivors. Candidates
        come sorted by configuration, environment pairs before self pairs.
        """
        world, centre, rot, lo, hi = self._boxes(frames)
        env, mv = self._env, self._moving
        # Environment pairs, dense over (configuration, moving part, environment part).
        env_hit = (lo[0][:, :, None] <= env.hi[:, 0]) & (env.lo[:, 0] <= hi[0][:, :, None])
        for x in (1, 2):
            env_hit &= lo[x][:, :, None] <= env.hi[:, x]
            env_hit &= env.lo[:, x] <= hi[x][:, :, None]
        env_hit &= self._env_allowed
        n_env, a, b = np.nonzero(env_hit)
        k_env = self._env_id[a, b]
        # Self pairs.
        live = self._self_live if self.robot.within_limits_all(Q) else slice(None)
        sa, sb = self._self_a[live], self._self_b[live]
        n_self, k_self = np.nonzero(((lo[:, :, sa] <= hi[:, :, sb]) & (lo[:, :, sb] <= hi[:, :, sa])).all(axis=0))
        k_self = np.arange(len(self._self_a))[live][k_self]
        sa, sb = self._self_a, self._self_b
        keep = ~self._self_apart(Q, n_self, k_self)
        n_self, k_self = n_self[keep], k_self[keep]
        if len(n_env) + len(n_self) >= self.SAT_MIN_PAIRS:
            keep = ~_separated(centre[n_env, a], rot[n_env, a], mv.half[a], env.centre[b], env.rot[b], env.half[b])
            n_env, k_env = n_env[keep], k_env[keep]
            a, b = sa[k_self], sb[k_self]
            keep = ~_separated(
                centre[n_self, a], rot[n_self, a], mv.half[a], centre[n_self, b], rot[n_self, b], mv.half[b]
            )
            n_self, k_self = n_self[keep], k_self[keep]
        if len(n_self) == 0:
            return world, n_env, k_env
        rows = np.concatenate([n_env, n_self])
        order = np.argsort(rows, kind="stable")
        return world, rows[order], np.concatenate([k_env, k_self + len(self._env_a)])[order]

    # -------------------------------------------------------------- narrowphase

    def _narrowphase(self, world: np.ndarray, ids: list[int], first_only: bool) -> list[int]:
        """Pair ids (of ``ids``, in order) that FCL finds in contact for one configuration.

        ``world`` is that configuration's (M, 4, 4) moving-part transforms; a part's FCL object
        is moved there the first time a pair needs it.
        """
        rot, trans = world[:, :3, :3], world[:, :3, 3]
        objects, env_objects, table = self._moving.objects, self._env.objects, self._table
        posed = [False] * len(objects)
        collide, request, result = fcl.collide, self._request, fcl.CollisionResult()
        always_exact = self._always_exact
        found = []
        for k in ids:
            a, b, b_env = table[k]
            oa = objects[a]
            if not posed[a]:
                oa.setRotation(rot[a])
                oa.setTranslation(trans[a])
                posed[a] = True
            if b_env:
                ob = env_objects[b]
            else:
                ob = objects[b]
                if not posed[b]:
                    ob.setRotation(rot[b])
                    ob.setTranslation(trans[b])
                    posed[b] = True
            if k in always_exact:
                hit = self._padded_contact(k, world)
            elif collide(oa, ob, request, result):
                result = fcl.CollisionResult()  # the wrapper accumulates contacts into it
                hit = not self.padding or self._padded_contact(k, world)
            else:
                continue
            if hit:
                found.append(k)
                if first_only:
                    break
        return found

    def _padded_contact(self, pair: int, world: np.ndarray) -> bool:
        """With padding, after the offset solids touch: are the exact solids closer than the
        pads? (Penetration, or an FCL distance below the pads' sum: exact Minkowski semantics.)"""
        a, b, b_env = self._table[pair]
        mv = self._moving
        solid_a = _posed(mv.exact[a], world[a])
        solid_b = self._env.objects[b] if b_env else _posed(mv.exact[b], world[b])
        if fcl.collide(solid_a, solid_b, self._request, fcl.CollisionResult()):
            return True  # penetrating: no need for the surfaces
        surface_b = solid_b if b_env else _posed(mv.meshes[b], world[b])
        d = fcl.distance(_posed(mv.meshes[a], world[a]), surface_b, self._distance_request, fcl.DistanceResult())
        return d < (self.padding if b_env else 2 * self.self_padding)

    def _single(self, q) -> tuple[np.ndarray, list[int]]:
        """One configuration's moving-part transforms (M, 4, 4) and candidate pair ids.

        The same AABB test as :meth:`_broadphase` on 2-D arrays: for a single q numpy's
        per-call overhead, not arithmetic, is the cost, and this halves the calls. The
        oriented-box test is skipped (below ``SAT_MIN_PAIRS`` it costs more than it saves).
        """
        frames = self.robot.fk_array(q)
        mv, env = self._moving, self._env
        carrier = frames[mv.frame]
        rot = carrier[:, :3, :3]
        if self._moving_identity:
            world, box_rot = carrier, rot
        else:
            world, box_rot = carrier @ mv.local, rot @ mv.rot
        centre = (rot @ mv.centre[:, :, None])[:, :, 0] + carrier[:, :3, 3]
        extent = (np.abs(box_rot) @ mv.half[:, :, None])[:, :, 0]
        lo, hi = centre - extent, centre + extent
        env_hit = ((lo[:, None] <= env.hi) & (env.lo <= hi[:, None])).all(axis=2) & self._env_allowed
        sa, sb = self._self_a, self._self_b
        self_hit = np.flatnonzero(((lo[sa] <= hi[sb]) & (lo[sb] <= hi[sa])).all(axis=1))
        self_hit = self_hit[~self._self_apart(np.asarray(q, dtype=float)[None], np.zeros_like(self_hit), self_hit)]
        ids = self._env_id[env_hit].tolist()  # row-major: the pair table's order
        ids += (self_hit + len(self._env_a)).tolist()
        return world, ids

    def _contact(self, pair: int) -> Contact:
        return Contact(*self._pair_names[pair])

    # -------------------------------------------------------------- queries

    def check(self, q) -> Contact | None:
        """The first contact found at configuration ``q``, or None when it is collision-free."""
        world, ids = self._single(q)
        found = self._narrowphase(world, ids, first_only=True)
        return self._contact(found[0]) if found else None

    def contacts(self, q) -> list[Contact]:
        """Every pair in contact at ``q`` (one entry per named pair)."""
        world, ids = self._single(q)
        pairs = dict.fromkeys(self._pair_names[k] for k in self._narrowphase(world, ids, first_only=False))
        return [Contact(a, b) for a, b in pairs]

    def valid(self, q) -> bool:
        """True when ``q`` is collision-free."""
        return self.check(q) is None

    def check_batch(self, Q: np.ndarray) -> np.ndarray:
        """(N,) booleans, True where the configuration is collision-free (one ``fk_batch`` call)."""
        Q = np.asarray(Q, dtype=float).reshape(-1, len(self.robot.arm_joints))
        free = np.ones(len(Q), dtype=bool)
        if len(Q) == 0:
            return free
        world, rows, ids = self._broadphase(self.robot.fk_batch(Q), Q)
        if len(rows) == 0:
            return free
        # Runs of equal rows (np.r_ would cost more than the rest of this for a small batch).
        starts = (np.flatnonzero(rows[1:] != rows[:-1]) + 1).tolist()
        id_list = ids.tolist()
        for n, s, e in zip(rows[[0, *starts]].tolist(), [0, *starts], [*starts, len(rows)]):
            free[n] = not self._narrowphase(world[n], id_list[s:e], first_only=True)
        return free

    def distance(self, q) -> float:
        """Minimum distance (m) of the robot and held object to the environment, less the
        padding; 0.0 in contact.

        Pairs are visited in order of their AABB gap (a lower bound on their distance); the
        search stops once that bound reaches the best distance found.
        """
        q = np.asarray(q, dtype=float).reshape(1, len(self.robot.arm_joints))
        world, _, _, lo, hi = self._boxes(self.robot.fk_batch(q))
        world, lo, hi = world[0], lo[:, 0].T, hi[:, 0].T
        ea, eb, env = self._env_a, self._env_b, self._env
        if len(ea) == 0:
            return math.inf
        gap = np.maximum(0.0, np.maximum(env.lo[eb] - hi[ea], lo[ea] - env.hi[eb]))
        bound = np.linalg.norm(gap, axis=1)
        mv, posed = self._moving, set()
        best = math.inf
        for k in np.argsort(bound, kind="stable").tolist():
            if bound[k] >= best:  # the boxes are the padded solids': a bound on d - padding too
                break
            a, b = int(ea[k]), int(eb[k])
            if a not in posed:
                _posed(mv.exact[a], world[a])
                _posed(mv.meshes[a], world[a])
                posed.add(a)
            d = _gap(mv.exact[a], mv.meshes[a], env.objects[b], self._request) - self.padding
            if d <= 0:
                return 0.0
            best = min(best, d)
        return best

    # -------------------------------------------------------------- clearance (edge certificates)

    def pair_radii(self) -> np.ndarray:
        """(P, dof) per checked pair (pair-id order) and arm joint, a bound on how far the
        pair's two sides can move relative to each other per radian of that joint.

        A moving part's points move at most ``RobotModel.joint_radii`` per radian of each joint
        (link parts: their hull vertices; a held part: the corners of its bounding box). An
        environment pair moves with its part; a self pair only with the joints that move one side
        and not the other (a joint upstream of both moves them rigidly together), by at most
        the sum of the two sides' radii. So if a pair's clearance at ``q`` (:meth:`clearance_bounds`,
        :meth:`pair_clearance`) exceeds ``pair_radii() @ |q' - q|``, the pair is apart at every
        configuration of the box between ``q`` and ``q'``, the straight edge included.
        """
        if self._radii is None:
            mv, robot, links = self._moving, self.robot, self._geometry.links
            corners = np.array(np.meshgrid([-1.0, 1.0], [-1.0, 1.0], [-1.0, 1.0])).reshape(3, -1).T
            radii, upstream = [], []
            for i, frame in enumerate(mv.frame):
                if i < len(links):  # a link part: its hull's vertices, in the link frame
                    v = robot.hull(links[i], links[:i].count(links[i]))[0] @ mv.local[i][:3, :3].T + mv.local[i][:3, 3]
                else:  # a held part: the corners of its (unpadded) box, in the tcp frame
                    v = mv.centre[i] + (corners * (mv.half[i] - self.padding)) @ mv.rot[i].T
                radii.append(robot.joint_radii(robot.links[frame], v))
                upstream.append(robot.upstream_joints(robot.links[frame]))
            radii, upstream = np.array(radii), np.array(upstream)
            env = radii[self._env_a]
            sa, sb = self._self_a, self._self_b
            own = ~(upstream[sa] & upstream[sb])
            self._radii = np.vstack([env, (radii[sa] + radii[sb]) * own]).reshape(-1, len(robot.arm_joints))
        return self._radii

    def clearance_bounds(self, Q: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """Lower bounds on every pair's clearance at each configuration, and the parts' poses.

        Returns ``(bounds (N, P), world (N, M, 4, 4))``. A pair's clearance is its exact distance
        less the distance at which it counts as in contact (``padding``, or ``2 * self_padding``
        for self pairs); the bound is the gap between the pair's bounding boxes, which hold the
        padded solids (0 where they overlap), or for a self pair with a table
        (:func:`self_pair_tables`) its cell's bound when that is larger.
        """
        Q = np.asarray(Q, dtype=float).reshape(-1, len(self.robot.arm_joints))
        world, _, _, lo, hi = self._boxes(self.robot.fk_batch(Q))
        env, ea, eb = self._env, self._env_a, self._env_b
        gap = np.maximum(0.0, np.maximum(env.lo[eb].T[:, None] - hi[:, :, ea], lo[:, :, ea] - env.hi[eb].T[:, None]))
        sa, sb = self._self_a, self._self_b
        self_gap = np.maximum(0.0, np.maximum(lo[:, :, sb] - hi[:, :, sa], lo[:, :, sa] - hi[:, :, sb]))
        self_bound = np.sqrt((self_gap**2).sum(axis=0))  # (N, S)
        # The self-pair tables' bounds where they are better (the wrist's boxes overlap).
        n, k = np.nonzero(np.broadcast_to(self._st_has, self_bound.shape))
        if len(k):
            j, lower, width, shape = self._st_joint[:, k], self._st_lower[:, k], self._st_width[:, k], self._st_shape[:, k]
            cell = np.floor((Q[n, j] - lower) / width).astype(np.int64)
            inside = ((cell >= 0) & (cell < shape)).all(axis=0)
            table = self._st_bound[np.where(inside, self._st_offset[k] + cell[0] * shape[1] + cell[1], 0)]
            self_bound[n, k] = np.maximum(self_bound[n, k], np.where(inside, table - 2 * self.self_padding, 0.0))
        return np.concatenate([np.sqrt((gap**2).sum(axis=0)), self_bound], axis=1), world

    def pair_clearance(self, world: np.ndarray, pair: int) -> float:
        """The exact clearance of pair ``pair`` (see :meth:`clearance_bounds`) with the moving
        parts at ``world`` (M, 4, 4); 0.0 when the solids touch or overlap, negative when
        closer than the padding."""
        a, b, b_env = self._table[pair]
        mv = self._moving
        solid_a, surface_a = _posed(mv.exact[a], world[a]), _posed(mv.meshes[a], world[a])
        if b_env:
            return _gap(solid_a, surface_a, self._env.objects[b], self._request) - self.padding
        solid_b, surface_b = _posed(mv.exact[b], world[b]), _posed(mv.meshes[b], world[b])
        return _gap(solid_a, surface_a, solid_b, self._request, surface_b) - 2 * self.self_padding

    def body_contacts(self, name: str) -> list[str]:
        """Scene bodies that body ``name`` interpenetrates (touching within 1e-4 m is not contact).

        The environment's FCL manager finds candidates (bodies whose parts collide with the
        body's); :func:`tamp.geometry.shapes.penetration` then discounts mere touching. The held
        body is tested at its pose at the scene's ``robot.q``; it is not part of the
        environment, so it is never in another body's answer.
        """
        assert self.scene is not None
        scene = self.scene
        if name not in scene.bodies:
            raise TampError(f"no body {name!r} in the scene")
        if scene.held is not None and name == scene.held.body:
            world = self.robot.tcp(scene.robot.q) @ scene.held.hand_to_object.matrix()
            objects = body_objects(scene.bodies[name], world)
        else:
            objects = [self._env.objects[i] for i in self._env.parts[name]]
        candidates: set[str] = set()
        request = fcl.CollisionRequest(num_max_contacts=1, enable_contact=True)

        def collect(o1, o2, _data) -> bool:
            result = fcl.CollisionResult()
            if fcl.collide(o1, o2, request, result):
                for contact in result.contacts:
                    for geom in (contact.o1, contact.o2):
                        owner = self._env.by_geometry.get(id(geom))
                        if owner is not None and owner != name:
                            candidates.add(owner)
            return False  # keep going: every candidate is wanted

        for obj in objects:
            self._env.manager.collide(obj, fcl.CollisionData(), collect)
        env = self._env
        parts = {other: [env.objects[i] for i in env.parts[other]] for other in candidates}
        return sorted(other for other in candidates if penetration(objects, parts[other], TOUCH_TOLERANCE))
