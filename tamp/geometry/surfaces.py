"""Body geometry shared by the classifiers: world bounds and horizontal faces.

A body's *supporting* faces are its triangles facing up (a table top, a rack's top plate,
the floor of a tray); its *covering* faces are those facing down (the underside of a rack's
plate). Working on faces rather than bounding boxes keeps L-shaped hooks, racks on legs
and rotated boxes exact: a point is over a face only if it is over one of its triangles.
"""

from __future__ import annotations

from functools import lru_cache

import numpy as np

from tamp.errors import TampError
from tamp.geometry.scene import Body, Scene, Shape
from tamp.geometry.shapes import to_trimesh

# A face within about 5 degrees of horizontal supports or covers (cos 5 deg = 0.9962).
HORIZONTAL_COS = 0.996
# How far outside a triangle a point may be and still count as over it (m): the centre of
# a block placed at a table's centre lies exactly on the diagonal of the top's two triangles.
EDGE_TOLERANCE = 1e-9


def body(scene: Scene, name: str) -> Body:
    """The body called ``name``; a classifier asked about an unknown body is an input error."""
    try:
        return scene.bodies[name]
    except KeyError:
        raise TampError(f"no body {name} in the scene (bodies: {' '.join(scene.bodies) or 'none'})") from None


def is_held(scene: Scene, name: str) -> bool:
    return scene.held is not None and scene.held.body == name


@lru_cache(maxsize=1024)
def _local_mesh(shape: Shape) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Vertices, faces and face normals of a shape in its own frame (shapes are immutable)."""
    mesh = to_trimesh(shape)
    return np.asarray(mesh.vertices, float), np.asarray(mesh.faces, int), np.asarray(mesh.face_normals, float)


@lru_cache(maxsize=4096)
def _world_mesh(item: Body) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """World-frame vertices, faces and face normals of a body at its pose."""
    vertices, faces, normals = _local_mesh(item.shape)
    m = item.pose.matrix()
    rotation = m[:3, :3]
    return vertices @ rotation.T + m[:3, 3], faces, normals @ rotation.T


def bounds(item: Body) -> tuple[np.ndarray, np.ndarray]:
    """World axis-aligned bounds (min corner, max corner) of a body."""
    vertices = _world_mesh(item)[0]
    return vertices.min(axis=0), vertices.max(axis=0)


def centre_xy(item: Body) -> np.ndarray:
    """The xy centre of a body's bounds (for a compound the pose origin may be anywhere)."""
    lo, hi = bounds(item)
    return (lo[:2] + hi[:2]) / 2


def horizontal_faces(item: Body, up: bool) -> tuple[np.ndarray, np.ndarray]:
    """Heights ``(k,)`` and xy triangles ``(k, 3, 2)`` of the faces facing up (or down)."""
    vertices, faces, normals = _world_mesh(item)
    nz = normals[:, 2] if up else -normals[:, 2]
    keep = faces[nz > HORIZONTAL_COS]
    triangles = vertices[keep]  # (k, 3, 3)
    return triangles[:, :, 2].mean(axis=1), triangles[:, :, :2]


def over(triangles: np.ndarray, point: np.ndarray) -> np.ndarray:
    """Which xy triangles contain ``point`` (edges included), as a boolean mask."""
    a, b, c = triangles[:, 0], triangles[:, 1], triangles[:, 2]

    def side(u: np.ndarray, v: np.ndarray) -> np.ndarray:
        return (v[:, 0] - u[:, 0]) * (point[1] - u[:, 1]) - (v[:, 1] - u[:, 1]) * (point[0] - u[:, 0])

    s1, s2, s3 = side(a, b), side(b, c), side(c, a)
    has_neg = (s1 < -EDGE_TOLERANCE) | (s2 < -EDGE_TOLERANCE) | (s3 < -EDGE_TOLERANCE)
    has_pos = (s1 > EDGE_TOLERANCE) | (s2 > EDGE_TOLERANCE) | (s3 > EDGE_TOLERANCE)
    return ~(has_neg & has_pos)
