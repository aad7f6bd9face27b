"""A robot's URDF, read with ``xml.etree`` (not PyBullet, so kinematics stays plain numpy):
the joints in chain order and each link's collision geometry (meshes and primitives).
:class:`tamp.geometry.robot.RobotModel` is built from it."""

from __future__ import annotations

import math
import os
import xml.etree.ElementTree as ET
from dataclasses import dataclass
from functools import lru_cache
from typing import Literal

import numpy as np
import pybullet_data
import trimesh

from tamp.errors import TampError
from tamp.geometry.transforms import quat_to_matrix, rpy_to_quat


@dataclass(frozen=True, eq=False)
class Joint:
    """One URDF joint. ``origin`` is the child frame in the parent frame at zero joint value."""

    name: str
    kind: str  # revolute, continuous, prismatic, fixed
    parent: str
    child: str
    origin: np.ndarray
    axis: np.ndarray
    lower: float = -math.inf
    upper: float = math.inf


@dataclass(frozen=True, eq=False)
class LinkGeometry:
    """One collision element of a link, at ``origin`` in the link frame.

    ``kind`` is ``mesh`` (then ``mesh`` holds the file's triangles, scaled), ``box`` (``size`` =
    full extents), ``cylinder`` (``size`` = (radius, length along z)) or ``sphere`` (``size`` =
    (radius,)).
    """

    kind: Literal["mesh", "box", "cylinder", "sphere"]
    origin: np.ndarray
    size: tuple[float, ...] = ()
    mesh: trimesh.Trimesh | None = None
    source: str = ""

    def points(self) -> np.ndarray:
        """Points whose convex hull is the element (mesh: the vertices its faces use)."""
        if self.kind == "mesh":
            assert self.mesh is not None
            return np.asarray(self.mesh.vertices)[np.unique(np.asarray(self.mesh.faces))]
        if self.kind == "box":
            return trimesh.creation.box(extents=self.size).vertices
        if self.kind == "cylinder":
            return trimesh.creation.cylinder(radius=self.size[0], height=self.size[1], sections=32).vertices
        return trimesh.creation.icosphere(subdivisions=2, radius=self.size[0]).vertices


def resolve_urdf(urdf: str) -> str:
    """An absolute URDF path: relative names are looked up in ``pybullet_data``."""
    path = urdf if os.path.isabs(urdf) else os.path.join(pybullet_data.getDataPath(), urdf)
    if not os.path.exists(path):
        raise TampError(f"URDF not found: {path}")
    return path


def _floats(text: str | None, default: tuple[float, ...]) -> np.ndarray:
    return np.array([float(v) for v in text.split()]) if text else np.array(default, dtype=float)


def _origin(element: ET.Element | None) -> np.ndarray:
    """The 4x4 transform of an ``<origin xyz rpy>`` element (identity when absent)."""
    t = np.eye(4)
    if element is None:
        return t
    xyz = _floats(element.get("xyz"), (0.0, 0.0, 0.0))
    rpy = _floats(element.get("rpy"), (0.0, 0.0, 0.0))
    t[:3, :3] = quat_to_matrix(rpy_to_quat(*rpy))
    t[:3, 3] = xyz
    return t


def _mesh_path(filename: str, urdf_dir: str) -> str:
    """A mesh filename as PyBullet resolves it: ``package://`` and ``file://`` relative to the URDF."""
    for prefix in ("package://", "file://"):
        if filename.startswith(prefix):
            filename = filename[len(prefix) :]
    return filename if os.path.isabs(filename) else os.path.join(urdf_dir, filename)


@lru_cache(maxsize=64)
def _load_mesh(path: str, scale: tuple[float, float, float]) -> trimesh.Trimesh:
    try:
        mesh = trimesh.load(path, force="mesh").copy()
    except (OSError, ValueError) as exc:
        raise TampError(f"cannot load collision mesh {path}: {exc}") from None
    mesh.apply_scale(scale)
    return mesh


def _collision_geometry(link: ET.Element, urdf_dir: str) -> list[LinkGeometry]:
    out = []
    for collision in link.findall("collision"):
        origin = _origin(collision.find("origin"))
        geometry = collision.find("geometry")
        shape = geometry[0] if geometry is not None and len(geometry) else None
        if shape is None:
            continue
        if shape.tag == "mesh":
            path = _mesh_path(shape.get("filename", ""), urdf_dir)
            scale = tuple(_floats(shape.get("scale"), (1.0, 1.0, 1.0)))
            out.append(LinkGeometry("mesh", origin, mesh=_load_mesh(path, scale), source=path))
        elif shape.tag == "box":
            out.append(LinkGeometry("box", origin, size=tuple(_floats(shape.get("size"), (0, 0, 0)))))
        elif shape.tag == "cylinder":
            out.append(LinkGeometry("cylinder", origin, size=(float(shape.get("radius")), float(shape.get("length")))))
        elif shape.tag == "sphere":
            out.append(LinkGeometry("sphere", origin, size=(float(shape.get("radius")),)))
    return out


def _joint(element: ET.Element) -> Joint:
    limit = element.find("limit")
    axis = element.find("axis")
    kind = element.get("type", "fixed")
    lower = float(limit.get("lower", -math.inf)) if limit is not None and kind != "continuous" else -math.inf
    upper = float(limit.get("upper", math.inf)) if limit is not None and kind != "continuous" else math.inf
    axis_v = _floats(axis.get("xyz") if axis is not None else None, (1.0, 0.0, 0.0))
    norm = np.linalg.norm(axis_v)
    return Joint(
        name=element.get("name", ""),
        kind=kind,
        parent=element.find("parent").get("link"),
        child=element.find("child").get("link"),
        origin=_origin(element.find("origin")),
        axis=axis_v / norm if norm > 0 else axis_v,
        lower=lower,
        upper=upper,
    )


def parse_urdf(path: str) -> tuple[list[str], dict[str, Joint], dict[str, list[LinkGeometry]]]:
    """Links in topological order (root first), joints by child link, collision geometry by link."""
    root = ET.parse(path).getroot()
    urdf_dir = os.path.dirname(path)
    geometry = {link.get("name"): _collision_geometry(link, urdf_dir) for link in root.findall("link")}
    joints = {j.child: j for j in (_joint(e) for e in root.findall("joint"))}
    roots = [name for name in geometry if name not in joints]
    if len(roots) != 1:
        raise TampError(f"{path}: expected one root link, found {roots}")
    children: dict[str, list[str]] = {}
    for j in joints.values():
        children.setdefault(j.parent, []).append(j.child)
    order, stack = [], [roots[0]]
    while stack:  # depth-first keeps each chain contiguous (link0 ... link7, hand, fingers)
        name = stack.pop()
        order.append(name)
        stack.extend(reversed(children.get(name, [])))
    return order, joints, geometry
