"""Convex hulls of link meshes (quickhull) and their outward offsets: what the collision
checker puts around each robot link (:class:`tamp.geometry.robot.RobotModel`)."""

from __future__ import annotations

import itertools
import math

import numpy as np


Vec3 = tuple[float, float, float]


def _face_plane(p: list[Vec3], tri: tuple[int, int, int]) -> tuple[Vec3, float]:
    """Unit normal and offset of a triangle's plane (plain floats: np.cross on 3-vectors is slow)."""
    (ax, ay, az), (bx, by, bz), (cx, cy, cz) = p[tri[0]], p[tri[1]], p[tri[2]]
    ux, uy, uz, vx, vy, vz = bx - ax, by - ay, bz - az, cx - ax, cy - ay, cz - az
    nx, ny, nz = uy * vz - uz * vy, uz * vx - ux * vz, ux * vy - uy * vx
    norm = math.sqrt(nx * nx + ny * ny + nz * nz) or 1.0
    nx, ny, nz = nx / norm, ny / norm, nz / norm
    return (nx, ny, nz), nx * ax + ny * ay + nz * az


def _initial_simplex(p: np.ndarray, tol: float) -> list[int]:
    i0 = int(np.argmin(p[:, 0]))
    i1 = int(np.argmax(np.linalg.norm(p - p[i0], axis=1)))
    line = (p[i1] - p[i0]) / np.linalg.norm(p[i1] - p[i0])
    off = p - p[i0]
    i2 = int(np.argmax(np.linalg.norm(off - np.outer(off @ line, line), axis=1)))
    normal = np.cross(p[i1] - p[i0], p[i2] - p[i0])
    normal /= np.linalg.norm(normal)
    i3 = int(np.argmax(np.abs(off @ normal)))
    if abs(off[i3] @ normal) <= tol:
        raise ValueError("convex hull of coplanar points")
    return [i0, i1, i2, i3]


def convex_hull(points: np.ndarray, rel_tol: float = 1e-9) -> tuple[np.ndarray, np.ndarray]:
    """Convex hull of 3-D points: ``(vertices (V, 3), triangles (F, 3))``, outward-facing.

    An incremental hull whose visible region is grown from the farthest-seen face through face
    neighbours, so the horizon is always one loop (robust to the near-coplanar points that
    cylinder-like link meshes are full of). Written here because trimesh's hull needs scipy,
    which this project does not depend on; meshes are small (a few thousand points at most)
    and hulls are computed once per robot model.
    """
    p = np.unique(np.asarray(points, dtype=float), axis=0)
    pts = [tuple(v) for v in p.tolist()]
    tol = rel_tol * max(float(np.ptp(p, axis=0).max()), 1e-12)
    simplex = _initial_simplex(p, tol)
    centre = p[simplex].mean(axis=0)
    cap = 8 * len(p) + 16  # faces ever created; grown when needed
    normals, offsets = np.zeros((cap, 3)), np.zeros(cap)
    alive = np.zeros(cap, dtype=bool)
    faces: dict[int, tuple[int, int, int]] = {}
    edge_face: dict[tuple[int, int], int] = {}
    ids = itertools.count()
    next_id = [0]

    def add(tri: tuple[int, int, int]) -> None:
        nonlocal normals, offsets, alive
        n, d = _face_plane(pts, tri)
        if n[0] * centre[0] + n[1] * centre[1] + n[2] * centre[2] > d:  # point away from the inside
            tri, n, d = (tri[0], tri[2], tri[1]), (-n[0], -n[1], -n[2]), -d
        fid = next(ids)
        next_id[0] = fid + 1
        if fid >= len(offsets):
            normals = np.vstack([normals, np.zeros_like(normals)])
            offsets = np.concatenate([offsets, np.zeros_like(offsets)])
            alive = np.concatenate([alive, np.zeros_like(alive)])
        normals[fid], offsets[fid], alive[fid] = n, d, True
        faces[fid] = tri
        for k in range(3):
            edge_face[(tri[k], tri[(k + 1) % 3])] = fid

    a, b, c, d = simplex
    for tri in ((a, b, c), (a, b, d), (a, c, d), (b, c, d)):
        add(tri)
    others = np.setdiff1d(np.arange(len(p)), simplex)
    # Far points first: most later points then fall inside and are skipped cheaply.
    for i in others[np.argsort(-np.linalg.norm(p[others] - centre, axis=1))].tolist():
        used = next_id[0]  # face ids only grow: rows past this were never written
        dist = np.where(alive[:used], normals[:used] @ p[i] - offsets[:used], -np.inf)
        start = int(np.argmax(dist))
        if dist[start] <= tol:
            continue
        visible = _visible_region(start, faces, normals, offsets, edge_face, p[i], tol)
        horizon = [
            (tri[k], tri[(k + 1) % 3])
            for f in visible
            for tri in (faces[f],)
            for k in range(3)
            if edge_face.get((tri[(k + 1) % 3], tri[k])) not in visible
        ]
        for f in visible:
            tri = faces.pop(f)
            alive[f] = False
            for k in range(3):
                edge_face.pop((tri[k], tri[(k + 1) % 3]), None)
        for u, v in horizon:
            add((u, v, i))
    tris = np.array(list(faces.values()), dtype=np.int64)
    used, inverse = np.unique(tris, return_inverse=True)
    return p[used], inverse.reshape(-1, 3)


def _visible_region(
    start: int,
    faces: dict[int, tuple[int, int, int]],
    normals: np.ndarray,
    offsets: np.ndarray,
    edge_face: dict[tuple[int, int], int],
    point: np.ndarray,
    tol: float,
) -> set[int]:
    """Faces seen from ``point`` that are connected to ``start`` through seen faces."""
    region, frontier = {start}, [start]
    while frontier:
        tri = faces[frontier.pop()]
        for k in range(3):
            nb = edge_face.get((tri[(k + 1) % 3], tri[k]))
            if nb is not None and nb not in region and normals[nb] @ point - offsets[nb] > tol:
                region.add(nb)
                frontier.append(nb)
    return region


def offset_hull(vertices: np.ndarray, faces: np.ndarray, radius: float) -> tuple[np.ndarray, np.ndarray]:
    """A hull that contains this hull grown by ``radius`` (its Minkowski sum with a ball).

    Each vertex moves along its normal ``n`` (the centre of its faces' normals ``n_f``) by
    ``radius / min(n . n_f)``. Every direction ``d`` lies in some vertex's
    normal cone, where ``n . d >= min(n . n_f)``, so the moved vertex is at least ``radius``
    further out along ``d``: the result contains the grown hull. It keeps the original's
    vertex count and shape (a mitred plane offset would add clusters of micrometre faces, on
    which FCL's convex-convex GJK loses accuracy). The excess is largest at sharp corners
    (``(sqrt(3) - 1) * radius`` at a box corner, ``0.8 * radius`` at the Panda's fingertips)
    and zero on flat regions.
    """
    if radius <= 0:
        return vertices, faces
    tri = vertices[faces]
    normals = np.cross(tri[:, 1] - tri[:, 0], tri[:, 2] - tri[:, 0])
    normals /= np.linalg.norm(normals, axis=1, keepdims=True)
    incident: list[list[int]] = [[] for _ in vertices]
    for f, tri_ in enumerate(faces.tolist()):
        for v in tri_:
            incident[v].append(f)
    vertex_normals = np.array([_cone_axis(normals[fs]) for fs in incident])
    cos = np.array([float((normals[fs] @ n).min()) for fs, n in zip(incident, vertex_normals)])
    if cos.min() <= 0.05:
        raise ValueError("hull vertex with a normal cone too wide to offset")
    return convex_hull(vertices + (radius / cos)[:, None] * vertex_normals)


def _cone_axis(normals: np.ndarray, iterations: int = 64) -> np.ndarray:
    """A unit vector near the centre of the cone of unit ``normals`` (maximising the smallest
    cosine to them): the centre of their smallest enclosing ball (Badoiu-Clarkson)."""
    centre = normals.mean(axis=0)
    for i in range(1, iterations + 1):
        far = normals[np.argmax(np.linalg.norm(normals - centre, axis=1))]
        centre = centre + (far - centre) / (i + 1)
    return centre / np.linalg.norm(centre)
