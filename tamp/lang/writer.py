"""Write domains and problems back as PDDL text (round-trips through the parser)."""

from __future__ import annotations

from tamp.geometry.scene_spec import (
    ROBOT_MODELS,
    BodySpec,
    BoxSpec,
    CompoundSpec,
    CylinderSpec,
    PrimitiveSpec,
    RobotSpec,
    SceneSpec,
    ShapeSpec,
    SphereSpec,
    Value,
    format_number,
)
from tamp.model import Domain, Problem
from tamp.model.writers import WRITERS


def _typed(items: dict[str, str]) -> str:
    return " ".join(f"{name} - {type_name}" for name, type_name in items.items())


def _quote(text: str) -> str:
    return '"' + text.replace("\\", "\\\\").replace('"', '\\"') + '"'


@WRITERS.register("domain")
def domain_to_pddl(domain: Domain) -> str:
    lines = [f"(define (domain {domain.name})"]
    if domain.requirements:
        lines.append(f"  (:requirements {' '.join(domain.requirements)})")
    types = {t: p for t, p in domain.types.items() if t != "object"}
    if types:
        lines.append(f"  (:types {_typed({t: p or 'object' for t, p in types.items()})})")
    if domain.constants:
        lines.append(f"  (:constants {_typed(domain.constants)})")
    lines.append("  (:predicates")
    for pred in domain.predicates.values():
        params = " ".join(str(p) for p in pred.parameters)
        text = f" :text {_quote(pred.text)}" if pred.text else ""
        lines.append(f"    ({pred.name}{' ' + params if params else ''}){text}")
    lines.append("  )")
    for skill in domain.skills.values():
        params = " ".join(str(p) for p in skill.parameters)
        lines.append(f"  (:action {skill.name}")
        lines.append(f"    :parameters ({params})")
        if skill.text:
            lines.append(f"    :text {_quote(skill.text)}")
        lines.append(f"    :precondition {skill.precondition}")
        lines.append(f"    :effect {skill.effect})")
    lines.append(")")
    return "\n".join(lines) + "\n"


@WRITERS.register("problem")
def problem_to_pddl(problem: Problem) -> str:
    lines = [f"(define (problem {problem.name})", f"  (:domain {problem.domain.name})"]
    if problem.instruction:
        lines.append(f"  (:instruction {_quote(problem.instruction)})")
    if problem.objects:
        lines.append(f"  (:objects {_typed(problem.objects)})")
    lines.append("  (:init")
    lines.extend(f"    {atom}" for atom in problem.init)
    lines.append("  )")
    lines.append(f"  (:goal {problem.goal})")
    if problem.scene is not None:
        # A :scene-file is written inline, so the text stands alone (mesh paths stay as written).
        lines.append("  " + scene_to_pddl(problem.scene).replace("\n", "\n  "))
    lines.append(")")
    return "\n".join(lines) + "\n"


# ---------------------------------------------------------------------- scenes


def _value(value: Value) -> str:
    return format_number(value) if isinstance(value, (int, float)) else str(value)


def _values(values: tuple[Value, ...]) -> str:
    return "(" + " ".join(_value(v) for v in values) + ")"


def _primitive(shape: PrimitiveSpec) -> str:
    """A primitive's shape text without the leading keyword marker (``box (x y z)``)."""
    if isinstance(shape, BoxSpec):
        return f"box {_values(shape.size)}"
    if isinstance(shape, CylinderSpec):
        return f"cylinder {_values((shape.radius, shape.height))}"
    if isinstance(shape, SphereSpec):
        return f"sphere {_value(shape.radius)}"
    scale = "" if shape.scale == 1.0 else f" :scale {_value(shape.scale)}"
    return f"mesh {_quote(shape.path)}{scale}"


def _orientation(rpy: tuple[Value, Value, Value]) -> str:
    if rpy == (0.0, 0.0, 0.0):
        return ""
    if rpy[:2] == (0.0, 0.0):
        return f" :yaw {_value(rpy[2])}"
    return f" :rpy {_values(rpy)}"


def _shape(shape: ShapeSpec) -> str:
    if isinstance(shape, CompoundSpec):
        parts = []
        for part in shape.parts:
            at = "" if part.at == (0.0, 0.0, 0.0) else f" :at {_values(part.at)}"
            parts.append(f"({_primitive(part.shape)}{at}{_orientation(part.rpy)})")
        return f":compound ({' '.join(parts)})"
    return ":" + _primitive(shape)


def _robot(robot: RobotSpec) -> str:
    text = f"(robot {robot.name}"
    model = ROBOT_MODELS.get(robot.name)
    if model is None or robot.urdf != model[0]:
        text += f" :urdf {_quote(robot.urdf)}"
    text += f" :base {_values(robot.base)}"
    if robot.yaw != 0.0:
        text += f" :yaw {_value(robot.yaw)}"
    if model is None or tuple(robot.q) != tuple(model[1]):
        text += f" :q {_values(robot.q)}"
    return text + ")"


def _body(body: BodySpec) -> str:
    kind = "movable" if body.movable else "fixed"
    return (
        f"({kind} {body.name} {_shape(body.shape)} :pose {_values(body.position)}"
        f"{_orientation(body.rpy)} :color {_values(body.color)})"
    )


def scene_to_pddl(scene: SceneSpec) -> str:
    """The ``(:scene ...)`` form of a scene spec (colours as RGBA, distributions kept)."""
    lines = ["(:scene", "  " + _robot(scene.robot)]
    lines.extend("  " + _body(body) for body in scene.bodies.values())
    lines[-1] += ")"
    return "\n".join(lines)
