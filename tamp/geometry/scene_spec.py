"""Scene descriptions as written in a problem's ``(:scene ...)``, sampled into :class:`Scene` values.

A :class:`SceneSpec` is the scene *family* a problem describes: every number in it
(a size, a position coordinate, a yaw, a colour component) is either a float or a
:class:`Uniform` distribution. :meth:`SceneSpec.sample` draws one geometric instance:
the same seed always gives the same scene, different seeds give different ones, and
samples whose bodies interpenetrate are rejected and redrawn.

Specs keep the source position of every declaration so that errors found only after
sampling (a pose inside another body) still point at the line that caused them.
"""

from __future__ import annotations

from collections import Counter
from dataclasses import dataclass, field
from pathlib import Path
from typing import Union

import numpy as np

from tamp.errors import SourcePos, TampError
from tamp.geometry.scene import PANDA_HOME, PANDA_URDF, Body, Box, Compound, Cylinder, Mesh, Robot, Scene, Shape, Sphere
from tamp.geometry.transforms import Pose

DEFAULT_SEED = 0  # what ``sample(None)`` uses, so loading a problem twice gives the same scene
MAX_SAMPLES = 100  # rejection-sampling attempts before overlapping bodies are an error
DEFAULT_COLOR = (0.7, 0.7, 0.7, 1.0)

# Named colours (RGBA). "grey" is an alias of "gray".
COLORS: dict[str, tuple[float, float, float, float]] = {
    "red": (0.9, 0.1, 0.1, 1.0),
    "green": (0.1, 0.7, 0.2, 1.0),
    "blue": (0.1, 0.3, 0.9, 1.0),
    "yellow": (0.95, 0.85, 0.1, 1.0),
    "cyan": (0.1, 0.8, 0.9, 1.0),
    "magenta": (0.85, 0.1, 0.8, 1.0),
    "white": (1.0, 1.0, 1.0, 1.0),
    "black": (0.05, 0.05, 0.05, 1.0),
    "gray": (0.5, 0.5, 0.5, 1.0),
    "grey": (0.5, 0.5, 0.5, 1.0),
    "orange": (1.0, 0.55, 0.1, 1.0),
    "purple": (0.5, 0.2, 0.7, 1.0),
    "brown": (0.55, 0.35, 0.2, 1.0),
}

# Robot models known by name: (URDF in pybullet_data, home joint values).
ROBOT_MODELS: dict[str, tuple[str, tuple[float, ...]]] = {"panda": (PANDA_URDF, PANDA_HOME)}


# ---------------------------------------------------------------------- numbers


@dataclass(frozen=True)
class Uniform:
    """A number drawn uniformly from ``[low, high]`` each time the scene is sampled."""

    low: float
    high: float
    pos: SourcePos | None = field(default=None, compare=False, repr=False)

    def sample(self, rng: np.random.Generator) -> float:
        return float(rng.uniform(self.low, self.high))

    def __str__(self) -> str:
        return f"(uniform {format_number(self.low)} {format_number(self.high)})"


Value = Union[float, Uniform]
Vec3 = tuple[Value, Value, Value]
ZERO3: Vec3 = (0.0, 0.0, 0.0)


def draw(value: Value, rng: np.random.Generator) -> float:
    """A float for ``value``: itself, or a sample of its distribution."""
    return value.sample(rng) if isinstance(value, Uniform) else float(value)


def draw_all(values: tuple[Value, ...], rng: np.random.Generator) -> tuple[float, ...]:
    return tuple(draw(v, rng) for v in values)


def is_random(value: Value) -> bool:
    return isinstance(value, Uniform)


def format_number(value: float) -> str:
    """The shortest text that reads back as the same float (integers without a point)."""
    if float(value).is_integer() and abs(value) < 1e15:
        return str(int(value))
    return repr(float(value))


# ---------------------------------------------------------------------- shapes


@dataclass(frozen=True)
class BoxSpec:
    size: Vec3  # full extents along x, y, z

    def values(self) -> tuple[Value, ...]:
        return self.size

    def sample(self, rng: np.random.Generator, base_dir: Path | None) -> Box:
        return Box(draw_all(self.size, rng))  # type: ignore[arg-type]


@dataclass(frozen=True)
class CylinderSpec:
    radius: Value
    height: Value

    def values(self) -> tuple[Value, ...]:
        return (self.radius, self.height)

    def sample(self, rng: np.random.Generator, base_dir: Path | None) -> Cylinder:
        return Cylinder(draw(self.radius, rng), draw(self.height, rng))


@dataclass(frozen=True)
class SphereSpec:
    radius: Value

    def values(self) -> tuple[Value, ...]:
        return (self.radius,)

    def sample(self, rng: np.random.Generator, base_dir: Path | None) -> Sphere:
        return Sphere(draw(self.radius, rng))


@dataclass(frozen=True)
class MeshSpec:
    """A mesh file; a relative ``path`` is relative to the file the scene is written in."""

    path: str
    scale: Value = 1.0
    pos: SourcePos | None = field(default=None, compare=False, repr=False)  # of the path string

    def values(self) -> tuple[Value, ...]:
        return (self.scale,)

    def resolved(self, base_dir: Path | None) -> Path:
        path = Path(self.path)
        return path if path.is_absolute() or base_dir is None else base_dir / path

    def sample(self, rng: np.random.Generator, base_dir: Path | None) -> Mesh:
        # The sampled scene holds the resolved path, so it can be used without the spec.
        return Mesh(str(self.resolved(base_dir)), draw(self.scale, rng))


PrimitiveSpec = Union[BoxSpec, CylinderSpec, SphereSpec, MeshSpec]


@dataclass(frozen=True)
class PartSpec:
    """One primitive of a compound, at ``at`` with roll/pitch/yaw ``rpy`` in the body frame."""

    shape: PrimitiveSpec
    at: Vec3 = ZERO3
    rpy: Vec3 = ZERO3

    def values(self) -> tuple[Value, ...]:
        return (*self.shape.values(), *self.at, *self.rpy)


@dataclass(frozen=True)
class CompoundSpec:
    parts: tuple[PartSpec, ...]

    def values(self) -> tuple[Value, ...]:
        return tuple(v for part in self.parts for v in part.values())

    def sample(self, rng: np.random.Generator, base_dir: Path | None) -> Compound:
        parts = []
        for part in self.parts:
            shape = part.shape.sample(rng, base_dir)
            parts.append((shape, Pose.from_xyz_rpy(draw_all(part.at, rng), draw_all(part.rpy, rng))))
        return Compound(tuple(parts))


ShapeSpec = Union[BoxSpec, CylinderSpec, SphereSpec, MeshSpec, CompoundSpec]


def mesh_specs(shape: ShapeSpec) -> list[MeshSpec]:
    """The mesh files a shape uses (itself, or its compound parts)."""
    if isinstance(shape, MeshSpec):
        return [shape]
    if isinstance(shape, CompoundSpec):
        return [p.shape for p in shape.parts if isinstance(p.shape, MeshSpec)]
    return []


# ---------------------------------------------------------------------- bodies and robot


@dataclass(frozen=True)
class BodySpec:
    """A ``(fixed NAME ...)`` or ``(movable NAME ...)`` entry.

    ``position`` and ``rpy`` place the body frame in the world (the frame of a box,
    cylinder or sphere is its centre); ``pos`` is the position of the name in the source.
    """

    name: str
    shape: ShapeSpec
    position: Vec3 = ZERO3
    rpy: Vec3 = ZERO3
    movable: bool = True
    color: tuple[Value, Value, Value, Value] = DEFAULT_COLOR
    pos: SourcePos | None = field(default=None, compare=False, repr=False)

    def values(self) -> tuple[Value, ...]:
        return (*self.shape.values(), *self.position, *self.rpy, *self.color)

    def sample(self, rng: np.random.Generator, base_dir: Path | None) -> Body:
        shape: Shape = self.shape.sample(rng, base_dir)
        pose = Pose.from_xyz_rpy(draw_all(self.position, rng), draw_all(self.rpy, rng))
        color = draw_all(self.color, rng)
        return Body(self.name, shape, pose, self.movable, color)  # type: ignore[arg-type]


@dataclass(frozen=True)
class RobotSpec:
    """The ``(robot NAME ...)`` entry: a model by name (``panda``) or any ``:urdf``.

    A relative ``urdf`` is looked up beside the scene's file first and otherwise left
    to pybullet_data (where ``franka_panda/panda.urdf`` lives).
    """

    name: str = "panda"
    urdf: str = PANDA_URDF
    base: Vec3 = ZERO3
    yaw: Value = 0.0
    q: tuple[Value, ...] = PANDA_HOME
    pos: SourcePos | None = field(default=None, compare=False, repr=False)

    def values(self) -> tuple[Value, ...]:
        return (*self.base, self.yaw, *self.q)

    def sample(self, rng: np.random.Generator, base_dir: Path | None) -> Robot:
        urdf = self.urdf
        if base_dir is not None and not Path(urdf).is_absolute() and (base_dir / urdf).is_file():
            urdf = str(base_dir / urdf)
        base = Pose.from_xyz_rpy(draw_all(self.base, rng), (0.0, 0.0, draw(self.yaw, rng)))
        return Robot(urdf, base, draw_all(self.q, rng))


# ---------------------------------------------------------------------- overlap


def interpenetrating(scene: Scene, tolerance: float = 1e-4) -> list[tuple[str, str]]:
    """Pairs of bodies that interpenetrate by more than ``tolerance``, earlier body first."""
    from tamp.geometry.shapes import overlapping_bodies  # fcl and trimesh only for geometric problems

    return overlapping_bodies(scene, tolerance)


# ---------------------------------------------------------------------- the scene


@dataclass
class SceneSpec:
    """A problem's scene: the robot and the bodies in declaration order, by name.

    ``file`` and ``source`` are the file the ``(:scene ...)`` form was read from and
    its text (the problem file, or a ``:scene-file``); ``base_dir`` is where relative
    mesh and URDF paths start. ``pos`` is the position of the ``(:scene`` form.
    """

    bodies: dict[str, BodySpec] = field(default_factory=dict)
    robot: RobotSpec = field(default_factory=RobotSpec)
    pos: SourcePos | None = None
    file: str | None = None
    source: str | None = field(default=None, repr=False)
    base_dir: Path | None = None

    def is_random(self) -> bool:
        """Whether any number is a distribution (so different seeds give different scenes)."""
        values = [*self.robot.values(), *(v for b in self.bodies.values() for v in b.values())]
        return any(is_random(v) for v in values)

    def meshes(self) -> list[tuple[str, MeshSpec]]:
        """``(body name, mesh spec)`` for every mesh file the scene uses."""
        return [(name, m) for name, body in self.bodies.items() for m in mesh_specs(body.shape)]

    def error(self, message: str, pos: SourcePos | None) -> TampError:
        """A :class:`TampError` at ``pos`` in this scene's source."""
        return TampError(message, pos or self.pos, file=self.file, source=self.source)

    def sample_once(self, rng: np.random.Generator) -> Scene:
        """One draw of every number, in declaration order (no overlap check)."""
        robot = self.robot.sample(rng, self.base_dir)
        bodies = {name: body.sample(rng, self.base_dir) for name, body in self.bodies.items()}
        return Scene(robot=robot, bodies=bodies)

    def sample(self, seed: int | None = None, max_samples: int = MAX_SAMPLES) -> Scene:
        """A scene instance for ``seed`` (``None`` means :data:`DEFAULT_SEED`).

        Samples whose bodies interpenetrate are redrawn, up to ``max_samples`` times (once
        when nothing is random); then the pair that overlapped most often is an error at the
        later body's declaration.
        """
        rng = np.random.default_rng(DEFAULT_SEED if seed is None else seed)
        attempts = max_samples if self.is_random() else 1
        counts: Counter[tuple[str, str]] = Counter()
        for _ in range(attempts):
            scene = self.sample_once(rng)
            pairs = interpenetrating(scene)
            if not pairs:
                return scene
            counts.update(pairs)
        (first, later), _ = counts.most_common(1)[0]
        detail = f" in all {attempts} samples for seed {DEFAULT_SEED if seed is None else seed}" if attempts > 1 else ""
        raise self.error(
            f"body {later} overlaps body {first}{detail}: the pose of {later} is inside {first}",
            self.bodies[later].pos,
        )
