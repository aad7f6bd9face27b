"""Shapes as trimesh meshes and python-fcl collision geometries; body overlap tests."""

from __future__ import annotations

from functools import lru_cache

import fcl
import numpy as np
import trimesh

from tamp.errors import TampError
from tamp.geometry.scene import Body, Box, Compound, Cylinder, Mesh, Scene, Shape, Sphere
from tamp.geometry.transforms import Pose


@lru_cache(maxsize=256)
def load_mesh(path: str, scale: float = 1.0) -> trimesh.Trimesh:
    """A mesh file as one triangle mesh (scenes are merged), scaled."""
    try:
        loaded = trimesh.load(path, force="mesh")
    except (OSError, ValueError) as exc:
        raise TampError(f"cannot load mesh {path}: {exc}") from None
    mesh = loaded.copy()
    if scale != 1.0:
        mesh.apply_scale(scale)
    return mesh


def to_trimesh(shape: Shape) -> trimesh.Trimesh:
    """A triangle mesh of the shape in its own frame."""
    if isinstance(shape, Box):
        return trimesh.creation.box(extents=shape.size)
    if isinstance(shape, Cylinder):
        return trimesh.creation.cylinder(radius=shape.radius, height=shape.height, sections=24)
    if isinstance(shape, Sphere):
        return trimesh.creation.icosphere(subdivisions=2, radius=shape.radius)
    if isinstance(shape, Mesh):
        return load_mesh(shape.path, shape.scale)
    if isinstance(shape, Compound):
        parts = []
        for part, pose in shape.parts:
            mesh = to_trimesh(part).copy()
            mesh.apply_transform(pose.matrix())
            parts.append(mesh)
        return trimesh.util.concatenate(parts)
    raise TypeError(f"not a shape: {shape!r}")


def bvh(mesh: trimesh.Trimesh) -> fcl.BVHModel:
    model = fcl.BVHModel()
    model.beginModel(len(mesh.vertices), len(mesh.faces))
    model.addSubModel(np.asarray(mesh.vertices, dtype=float), np.asarray(mesh.faces, dtype=np.int64))
    model.endModel()
    return model


def fcl_geometries(shape: Shape) -> list[tuple[object, Pose]]:
    """FCL geometries of a shape with their poses in the shape frame (primitives stay primitives)."""
    if isinstance(shape, Box):
        return [(fcl.Box(*shape.size), Pose())]
    if isinstance(shape, Cylinder):
        return [(fcl.Cylinder(shape.radius, shape.height), Pose())]
    if isinstance(shape, Sphere):
        return [(fcl.Sphere(shape.radius), Pose())]
    if isinstance(shape, Mesh):
        return [(bvh(load_mesh(shape.path, shape.scale)), Pose())]
    if isinstance(shape, Compound):
        return [(geom, pose @ inner) for part, pose in shape.parts for geom, inner in fcl_geometries(part)]
    raise TypeError(f"not a shape: {shape!r}")


def fcl_transform(matrix: np.ndarray) -> fcl.Transform:
    return fcl.Transform(matrix[:3, :3], matrix[:3, 3])


def body_objects(body: Body, world: np.ndarray | None = None) -> list[fcl.CollisionObject]:
    """FCL collision objects of a body at its pose (or at the 4x4 ``world`` transform given)."""
    base = body.pose.matrix() if world is None else world
    return [fcl.CollisionObject(geom, fcl_transform(base @ local.matrix())) for geom, local in fcl_geometries(body.shape)]


def aabb(body: Body) -> tuple[np.ndarray, np.ndarray]:
    """World-frame axis-aligned bounds (min corner, max corner) of a body."""
    mesh = to_trimesh(body.shape).copy()
    mesh.apply_transform(body.pose.matrix())
    return mesh.bounds[0], mesh.bounds[1]


def penetration(a: list[fcl.CollisionObject], b: list[fcl.CollisionObject], tolerance: float = 1e-4) -> bool:
    """True when the two object sets interpenetrate by more than ``tolerance`` (touching is fine).

    Decided by contact depths: FCL's signed distance misreports bodies that only touch
    (a rotated box resting on a table can come back at -0.8 m).
    """
    request = fcl.CollisionRequest(num_max_contacts=16, enable_contact=True)
    for oa in a:
        for ob in b:
            result = fcl.CollisionResult()
            if fcl.collide(oa, ob, request, result) and any(c.penetration_depth > tolerance for c in result.contacts):
                return True
    return False


def overlapping_bodies(scene: Scene, tolerance: float = 1e-4) -> list[tuple[str, str]]:
    """Pairs of bodies that interpenetrate (a pose inside another body is a scene error)."""
    names = list(scene.bodies)
    objects = {n: body_objects(scene.bodies[n]) for n in names}
    return [
        (a, b)
        for i, a in enumerate(names)
        for b in names[i + 1 :]
        if penetration(objects[a], objects[b], tolerance)
    ]

