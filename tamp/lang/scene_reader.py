"""Scene sections: the s-expressions of ``(:scene ...)`` read into a SceneSpec.

The grammar keeps scenes as plain s-expressions (:class:`SAtom`, :class:`SList`) so that
every mistake in a body, shape, number or field gets its own message at the exact token.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from pathlib import Path
from typing import TYPE_CHECKING, Any, Callable, Union

from tamp.errors import SourcePos, TampError

if TYPE_CHECKING:
    from tamp.geometry.scene_spec import BodySpec, PartSpec, PrimitiveSpec, RobotSpec, SceneSpec, ShapeSpec, Value

@dataclass(frozen=True)
class SAtom:
    """A scene token: ``kind`` is NAME, NUMBER, STRING or FIELD; names and fields are lower case."""

    kind: str
    text: str
    pos: SourcePos | None
    number: float = 0.0


@dataclass(frozen=True)
class SList:
    """A parenthesised scene list; ``pos`` is its ``(``."""

    items: tuple["_SExpr", ...]
    pos: SourcePos | None


_SExpr = Union[SAtom, SList]

_SHAPE_FIELDS = (":box", ":cylinder", ":sphere", ":mesh", ":compound")
_PLACEMENT_FIELDS = (":pose", ":yaw", ":rpy", ":color", ":scale")
_ROBOT_FIELDS = (":base", ":yaw", ":urdf", ":q")
_PART_FIELDS = (":at", ":yaw", ":rpy", ":scale")
_PART_SHAPES = ("box", "cylinder", "sphere", "mesh")


def _show(expr: _SExpr) -> str:
    """A short rendering of a scene expression for messages."""
    if isinstance(expr, SAtom):
        return f'"{expr.text}"' if expr.kind == "STRING" else expr.text
    if not expr.items:
        return "()"
    head = expr.items[0]
    return f"({_show(head)} ...)" if isinstance(head, SAtom) else "(...)"


def _is_uniform(expr: _SExpr) -> bool:
    return isinstance(expr, SList) and bool(expr.items) and _is_name(expr.items[0], "uniform")


def _is_name(expr: _SExpr, text: str | None = None) -> bool:
    return isinstance(expr, SAtom) and expr.kind == "NAME" and (text is None or expr.text == text)


def _positive(value: float) -> str | None:
    return None if value > 0 else "must be positive"


def _unit(value: float) -> str | None:
    return None if 0 <= value <= 1 else "must be between 0 and 1"


_Check = Callable[[float], "str | None"]


class SceneReader:
    """Reads the entries of ``(:scene ...)`` into a :class:`SceneSpec`.

    The syntax (names and keywords are case-insensitive; ``;`` starts a comment)::

        (:scene
          (robot panda :base (0 0 0) :yaw 0)            ; or any name with :urdf "path" :q (...)
          (fixed table :box (1.6 1.2 0.04) :pose (0.4 0 -0.02) :color (0.8 0.7 0.6 1))
          (fixed rack :compound ((box (0.22 0.5 0.02) :at (0 0 0.1))
                                 (box (0.02 0.02 0.1) :at (0.1 0.24 0.05)))
                      :pose (0.6 -0.1 0))
          (movable red :box (0.05 0.05 0.05) :pose ((uniform 0.35 0.55) (uniform -0.2 0.2) 0.025)
                       :yaw (uniform -0.5 0.5) :color red)
          (movable mug :mesh "meshes/mug.obj" :scale 1.0 :pose (0.5 0.3 0))
          (movable can :cylinder (0.03 0.1) :pose (0.4 0.2 0.05))     ; radius height
          (movable ball :sphere 0.03 :pose (0.3 -0.2 0.03)))          ; radius

    Entries are ``robot`` (at most one; default: a Panda at the origin), ``fixed`` and
    ``movable`` bodies. A body has exactly one shape (``:box (X Y Z)`` full extents,
    ``:cylinder (RADIUS HEIGHT)``, ``:sphere RADIUS``, ``:mesh "file"`` with optional
    ``:scale S``, or ``:compound (PART ...)`` whose parts are ``(box (X Y Z) ...)``,
    ``(cylinder (R H) ...)``, ``(sphere R ...)`` or ``(mesh "file" :scale S ...)`` placed
    with ``:at (X Y Z)`` and ``:yaw`` / ``:rpy (R P Y)``), and optionally ``:pose (X Y Z)``
    (the centre of a primitive; default the origin), ``:yaw A`` or ``:rpy (R P Y)``
    (radians) and ``:color`` (a name of :data:`~tamp.geometry.scene_spec.COLORS` or
    ``(R G B)`` / ``(R G B A)`` in [0, 1]). Any number may be ``(uniform LO HI)``.
    """

    def __init__(self, file: str | None) -> None:
        self.file = file

    def read(self, entries: list[_SExpr], pos: SourcePos | None) -> SceneSpec:
        from tamp.geometry.scene_spec import SceneSpec

        base_dir = Path(self.file).parent if self.file is not None else None
        spec = SceneSpec(pos=pos, file=self.file, base_dir=base_dir)
        names: set[str] = set()
        robot_seen = False
        for entry in entries:
            if not isinstance(entry, SList) or not entry.items or not _is_name(entry.items[0]):
                raise TampError(
                    f"expected a scene entry (robot NAME ...), (fixed NAME ...) or (movable NAME ...), found {_show(entry)}",
                    entry.pos,
                )
            head = entry.items[0]
            assert isinstance(head, SAtom)
            if head.text == "robot":
                if robot_seen:
                    raise TampError("duplicate robot entry (a scene has one robot)", head.pos)
                robot_seen = True
                robot = self._robot(entry)
                if robot.name in names:
                    raise TampError(f"duplicate scene name {robot.name}", robot.pos)
                names.add(robot.name)
                spec.robot = robot
            elif head.text in ("fixed", "movable"):
                body = self._body(entry, head.text)
                if body.name in names:
                    raise TampError(f"duplicate body {body.name}", body.pos)
                names.add(body.name)
                spec.bodies[body.name] = body
            else:
                raise TampError(f"unknown scene entry {head.text} (expected robot, fixed or movable)", head.pos)
        return spec

    # -- entries ---------------------------------------------------------------
    def _name(self, entry: SList, kind: str) -> SAtom:
        if len(entry.items) < 2 or not _is_name(entry.items[1]):
            where = entry.items[1].pos if len(entry.items) > 1 else entry.pos
            found = f", found {_show(entry.items[1])}" if len(entry.items) > 1 else ""
            raise TampError(f"expected a name after {kind}{found}", where)
        name = entry.items[1]
        assert isinstance(name, SAtom)
        return name

    def _robot(self, entry: SList) -> RobotSpec:
        from tamp.geometry.scene_spec import ROBOT_MODELS, ZERO3, RobotSpec

        name = self._name(entry, "robot")
        where = f"robot {name.text}"
        fields = self._fields(entry.items[2:], _ROBOT_FIELDS, where)
        model = ROBOT_MODELS.get(name.text)
        if ":urdf" in fields:
            urdf = self._string(fields[":urdf"], ":urdf")
        elif model is not None:
            urdf = model[0]
        else:
            known = " ".join(sorted(ROBOT_MODELS))
            raise TampError(f"unknown robot model {name.text} (known: {known}); give its URDF with :urdf \"path\"", name.pos)
        if ":q" in fields:
            q = self._vector(fields[":q"][1], None, ":q", "joint values")
        elif model is not None:
            q = model[1]
        else:
            raise TampError(f"{where} needs :q (its home joint values) with a custom :urdf", name.pos)
        base = self._vector(fields[":base"][1], 3, ":base", "x y z") if ":base" in fields else ZERO3
        yaw = self._value(fields[":yaw"][1], ":yaw") if ":yaw" in fields else 0.0
        return RobotSpec(name.text, urdf, base, yaw, q, name.pos)

    def _body(self, entry: SList, kind: str) -> BodySpec:
        from tamp.geometry.scene_spec import DEFAULT_COLOR, ZERO3, BodySpec

        name = self._name(entry, kind)
        where = f"{kind} {name.text}"
        fields = self._fields(entry.items[2:], _SHAPE_FIELDS + _PLACEMENT_FIELDS, where)
        shapes = [key for key in fields if key in _SHAPE_FIELDS]
        if not shapes:
            raise TampError(f"{where} has no shape ({' '.join(_SHAPE_FIELDS)})", name.pos)
        if len(shapes) > 1:
            raise TampError(f"{where} has two shapes, {shapes[0]} and {shapes[1]}", fields[shapes[1]][0].pos)
        shape = self._shape(shapes[0], fields, where)
        position = self._vector(fields[":pose"][1], 3, ":pose", "x y z") if ":pose" in fields else ZERO3
        color = self._color(fields[":color"][1]) if ":color" in fields else DEFAULT_COLOR
        return BodySpec(name.text, shape, position, self._rpy(fields, where), kind == "movable", color, name.pos)

    # -- fields ----------------------------------------------------------------
    def _fields(self, items: tuple[_SExpr, ...], allowed: tuple[str, ...], where: str) -> dict[str, tuple[SAtom, _SExpr]]:
        """``:key value`` pairs by key; unknown, duplicate and value-less keys are errors."""
        out: dict[str, tuple[SAtom, _SExpr]] = {}
        i = 0
        while i < len(items):
            key = items[i]
            if not isinstance(key, SAtom) or key.kind != "FIELD":
                raise TampError(f"expected a field ({' '.join(allowed)}) in {where}, found {_show(key)}", key.pos)
            if key.text not in allowed:
                raise TampError(f"unknown field {key.text} in {where} (expected one of {' '.join(allowed)})", key.pos)
            if key.text in out:
                raise TampError(f"duplicate {key.text} in {where}", key.pos)
            value = items[i + 1] if i + 1 < len(items) else None
            if value is None or (isinstance(value, SAtom) and value.kind == "FIELD"):
                raise TampError(f"{key.text} in {where} has no value", key.pos)
            out[key.text] = (key, value)
            i += 2
        return out

    def _rpy(self, fields: dict[str, tuple[SAtom, _SExpr]], where: str) -> tuple[Value, Value, Value]:
        from tamp.geometry.scene_spec import ZERO3

        if ":yaw" in fields and ":rpy" in fields:
            later = max(fields[":yaw"][0], fields[":rpy"][0], key=lambda k: (k.pos.line, k.pos.column) if k.pos else (0, 0))
            raise TampError(f"{where} has both :yaw and :rpy; give one", later.pos)
        if ":rpy" in fields:
            return self._vector(fields[":rpy"][1], 3, ":rpy", "roll pitch yaw")
        if ":yaw" in fields:
            return (0.0, 0.0, self._value(fields[":yaw"][1], ":yaw"))
        return ZERO3

    def _string(self, field: tuple[SAtom, _SExpr], what: str) -> str:
        value = field[1]
        if not isinstance(value, SAtom) or value.kind != "STRING":
            raise TampError(f"{what} takes a quoted file name, found {_show(value)}", value.pos)
        return value.text

    # -- shapes ----------------------------------------------------------------
    def _shape(self, keyword: str, fields: dict[str, tuple[SAtom, _SExpr]], where: str) -> ShapeSpec:
        from tamp.geometry.scene_spec import CompoundSpec

        key, value = fields[keyword]
        if ":scale" in fields and keyword != ":mesh":
            raise TampError(f":scale applies to :mesh shapes, not {keyword} (in {where})", fields[":scale"][0].pos)
        if keyword == ":compound":
            if not isinstance(value, SList) or _is_uniform(value):
                raise TampError(f":compound takes a list of parts such as ((box (X Y Z) :at (X Y Z)) ...), found {_show(value)}", value.pos)
            if not value.items:
                raise TampError(f":compound in {where} has no parts", value.pos)
            return CompoundSpec(tuple(self._part(part) for part in value.items))
        scale = fields.get(":scale")
        return self._primitive(keyword.lstrip(":"), value, scale[1] if scale else None)

    def _primitive(self, kind: str, value: _SExpr, scale: _SExpr | None) -> PrimitiveSpec:
        from tamp.geometry.scene_spec import BoxSpec, CylinderSpec, MeshSpec, SphereSpec

        label = f":{kind}"
        if kind == "box":
            return BoxSpec(self._vector(value, 3, label, "x y z sizes", _positive, "box size"))  # type: ignore[arg-type]
        if kind == "cylinder":
            radius, height = self._vector(value, 2, label, "radius height", _positive, "cylinder size")
            return CylinderSpec(radius, height)
        if kind == "sphere":
            return SphereSpec(self._value(value, "sphere radius", _positive))
        if not isinstance(value, SAtom) or value.kind != "STRING":
            raise TampError(f"{label} takes a quoted file name, found {_show(value)}", value.pos)
        factor = self._value(scale, ":scale", _positive) if scale is not None else 1.0
        return MeshSpec(value.text, factor, value.pos)

    def _part(self, part: _SExpr) -> PartSpec:
        from tamp.geometry.scene_spec import ZERO3, PartSpec

        example = "(box (X Y Z) :at (X Y Z))"
        if not isinstance(part, SList) or not part.items or not _is_name(part.items[0]):
            raise TampError(f"expected a compound part such as {example}, found {_show(part)}", part.pos)
        head = part.items[0]
        assert isinstance(head, SAtom)
        if head.text not in _PART_SHAPES:
            raise TampError(f"unknown shape {head.text} in :compound (expected {', '.join(_PART_SHAPES)})", head.pos)
        if len(part.items) < 2:
            raise TampError(f"{head.text} part has no size", part.pos)
        fields = self._fields(part.items[2:], _PART_FIELDS, f"{head.text} part")
        if ":scale" in fields and head.text != "mesh":
            raise TampError(f":scale applies to mesh parts, not {head.text}", fields[":scale"][0].pos)
        scale = fields.get(":scale")
        shape = self._primitive(head.text, part.items[1], scale[1] if scale else None)
        at = self._vector(fields[":at"][1], 3, ":at", "x y z") if ":at" in fields else ZERO3
        return PartSpec(shape, at, self._rpy(fields, f"{head.text} part"))

    def _color(self, value: _SExpr) -> tuple[Value, Value, Value, Value]:
        from tamp.geometry.scene_spec import COLORS

        if _is_name(value):
            assert isinstance(value, SAtom)
            if value.text not in COLORS:
                raise TampError(f"unknown color {value.text} (known: {' '.join(COLORS)}; or (R G B A))", value.pos)
            return COLORS[value.text]
        if not isinstance(value, SList) or _is_uniform(value) or len(value.items) not in (3, 4):
            count = f"got {len(value.items)}" if isinstance(value, SList) and not _is_uniform(value) else f"found {_show(value)}"
            raise TampError(f":color takes a color name or 3-4 numbers (r g b [a]), {count}", value.pos)
        rgba = tuple(self._value(v, "color component", _unit) for v in value.items)
        return rgba if len(rgba) == 4 else (*rgba, 1.0)  # type: ignore[return-value]

    # -- numbers ---------------------------------------------------------------
    def _vector(
        self, value: _SExpr, n: int | None, label: str, names: str, check: _Check | None = None, what: str | None = None
    ) -> tuple[Value, ...]:
        """``n`` numbers in parentheses (one or more when ``n`` is None), e.g. ``:pose (x y z)``.

        ``label`` names the field in messages, ``names`` the numbers it wants, ``what`` one
        number (for ``check`` failures such as a negative size).
        """
        wanted = f"{n} numbers ({names})" if n is not None else f"a list of numbers ({names})"
        if not isinstance(value, SList) or _is_uniform(value):
            raise TampError(f"{label} takes {wanted}, found {_show(value)}", value.pos)
        if (n is not None and len(value.items) != n) or not value.items:
            raise TampError(f"{label} takes {wanted}, got {len(value.items)}", value.pos)
        return tuple(self._value(item, what or f"{label} value", check) for item in value.items)

    def _value(self, expr: _SExpr, what: str, check: _Check | None = None) -> Value:
        """A number or ``(uniform LO HI)``; ``check`` (e.g. positive) applies to both bounds."""
        from tamp.geometry.scene_spec import Uniform

        if isinstance(expr, SAtom) and expr.kind == "NUMBER":
            self._check(expr, expr.number, what, check)
            return expr.number
        if _is_uniform(expr):
            assert isinstance(expr, SList)
            bounds = expr.items[1:]
            if len(bounds) != 2 or not all(isinstance(b, SAtom) and b.kind == "NUMBER" for b in bounds):
                raise TampError(f"(uniform LO HI) takes 2 numbers, found {' '.join(_show(b) for b in bounds) or 'none'}", expr.pos)
            low, high = bounds
            assert isinstance(low, SAtom) and isinstance(high, SAtom)
            if low.number > high.number:
                raise TampError(f"(uniform {low.text} {high.text}): the low bound is above the high bound", expr.pos)
            self._check(low, low.number, what, check)
            self._check(high, high.number, what, check)
            return Uniform(low.number, high.number, expr.pos)
        raise TampError(f"expected a number or (uniform LO HI) for {what}, found {_show(expr)}", expr.pos)

    @staticmethod
    def _check(atom: SAtom, value: float, what: str, check: _Check | None) -> None:
        problem = check(value) if check is not None else None
        if problem is not None:
            raise TampError(f"{what} {problem}, got {atom.text}", atom.pos)
