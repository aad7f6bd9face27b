"""Semantic checks of domains and problems, parsed or built in Python.

Each check raises :class:`~tamp.errors.TampError` at the position of the offending node
(or of its nearest enclosing node that has one).
"""

from __future__ import annotations

import re
from typing import TYPE_CHECKING

from tamp.errors import SourcePos, TampError, did_you_mean
from tamp.model import (
    And,
    AndEffect,
    Atom,
    Domain,
    Equals,
    Exists,
    Forall,
    ForallEffect,
    Imply,
    Literal,
    Not,
    Or,
    Parameter,
    Problem,
    When,
    is_variable,
)
from tamp.model.domain import SUPPORTED_REQUIREMENTS

if TYPE_CHECKING:  # the geometry model loads only for problems with a scene
    from tamp.geometry.scene_spec import MeshSpec, SceneSpec

_PLACEHOLDER = re.compile(r"\{([^{}]*)\}")


def check_domain(domain: Domain) -> Domain:
    """Validate types, predicates and skills; return the domain."""
    try:
        _check_domain(domain)
    except TampError as err:
        raise err.with_source(domain.file, domain.source or "") if domain.source else err
    return domain


def check_problem(problem: Problem) -> Problem:
    """Validate a problem against its domain; return the problem."""
    try:
        _check_problem(problem)
    except TampError as err:
        raise err.with_source(problem.file, problem.source or "") if problem.source else err
    return problem


# ---------------------------------------------------------------------- domain


def _check_requirements(reqs: tuple[str, ...], pos: SourcePos | None) -> None:
    for req in reqs:
        if req not in SUPPORTED_REQUIREMENTS:
            raise TampError(f"unsupported requirement {req}", pos)


def _check_domain(domain: Domain) -> None:
    _check_requirements(domain.requirements, domain.positions.get("requirements"))
    types = domain.types
    types.setdefault("object", None)
    for name, parent in types.items():
        pos = domain.positions.get(f"type {name}")
        if parent is not None and parent not in types:
            raise TampError(
                f"type {name} has undefined parent type {parent}{did_you_mean(parent, types)}",
                domain.positions.get(f"parent {name}") or pos,
            )
        chain = [name]
        current = parent
        while current is not None:
            if current in chain:
                cycle = chain[chain.index(current):] + [current]
                raise TampError(
                    f"type {current} inherits from itself: {' -> '.join(cycle)}",
                    domain.positions.get(f"type {current}", pos),
                )
            chain.append(current)
            current = types.get(current)
    for const, type_name in domain.constants.items():
        _check_type(domain, type_name, _object_type_pos(domain.positions, const), f"constant {const}")
    for pred in domain.predicates.values():
        for param in pred.parameters:
            _check_type(domain, param.type, param.type_pos or param.pos or pred.pos, f"predicate {pred.name}")
        where = f"predicate {pred.name}"
        _check_template(pred.text, {p.name for p in pred.parameters}, domain.positions.get(f"text {where}") or pred.pos, where)
    for skill in domain.skills.values():
        scope: dict[str, str] = {}
        for param in skill.parameters:
            _check_type(domain, param.type, param.type_pos or param.pos or skill.pos, f"skill {skill.name}")
            if param.name in scope:
                raise TampError(f"duplicate parameter {param.name} in skill {skill.name}", param.pos or skill.pos)
            scope[param.name] = param.type
        ctx = _Context(domain, None, skill.pos, f"skill {skill.name}")
        ctx.formula(skill.precondition, scope)
        ctx.effect(skill.effect, scope)
        where = f"skill {skill.name}"
        _check_template(skill.text, set(scope), domain.positions.get(f"text {where}") or skill.pos, where)


def _check_type(domain: Domain, type_name: str, pos: SourcePos | None, where: str) -> None:
    if type_name not in domain.types:
        raise TampError(f"undefined type {type_name} in {where}{did_you_mean(type_name, domain.types)}", pos)


def _object_type_pos(positions: dict, name: str) -> SourcePos | None:
    """Where the type of object or constant ``name`` is written, else where the name is."""
    return positions.get(f"object type {name}") or positions.get(f"object {name}")


def _arg_pos(node: Atom | Equals, i: int, pos: SourcePos | None) -> SourcePos | None:
    """The position of argument ``i`` of ``node`` when parsed, else ``pos``."""
    return node.arg_pos[i] if i < len(node.arg_pos) and node.arg_pos[i] is not None else pos


def _check_template(text: str | None, names: set[str], pos: SourcePos | None, where: str) -> None:
    if text is None:
        return
    for match in _PLACEHOLDER.finditer(text):
        key = match.group(1).strip().lower()
        if key not in names:
            shown = " ".join(match.group(1).split())  # keep the message on one line
            raise TampError(f"text template of {where} names {{{shown}}}, which is not a parameter", pos)


class _Context:
    """Checks formulas and effects of one skill or problem goal."""

    def __init__(self, domain: Domain, problem: Problem | None, pos: SourcePos | None, where: str) -> None:
        self.domain = domain
        self.objects = problem.all_objects() if problem is not None else dict(domain.constants)
        self.pos = pos
        self.where = where

    def _term_type(self, term: str, scope: dict[str, str], pos: SourcePos | None) -> str:
        if is_variable(term):
            if term not in scope:
                raise TampError(f"unbound variable {term} in {self.where}{did_you_mean(term, scope)}", pos)
            return scope[term]
        if term not in self.objects:
            kind = "object or constant" if self.where == "goal" else "constant"
            raise TampError(f"undefined {kind} {term} in {self.where}{did_you_mean(term, self.objects)}", pos)
        return self.objects[term]

    def atom(self, atom: Atom, scope: dict[str, str], pos: SourcePos | None) -> None:
        pos = atom.pos or pos
        pred = self.domain.predicates.get(atom.predicate)
        if pred is None:
            raise TampError(
                f"undefined predicate {atom.predicate} in {self.where}{did_you_mean(atom.predicate, self.domain.predicates)}",
                atom.name_pos or pos,
            )
        if len(atom.args) != pred.arity:
            raise TampError(
                f"predicate {pred.name} takes {pred.arity} argument{'s' * (pred.arity != 1)}, "
                f"got {len(atom.args)} in {self.where}",
                pos,
            )
        for i, (term, param) in enumerate(zip(atom.args, pred.parameters)):
            actual = self._term_type(term, scope, _arg_pos(atom, i, pos))
            # A variable of a supertype may still be bound to a fitting object, so only
            # disjoint types are an error; a constant must fit exactly.
            ok = self.domain.is_subtype(actual, param.type) or (
                is_variable(term) and self.domain.is_subtype(param.type, actual)
            )
            if not ok:
                raise TampError(
                    f"{term} has type {actual}, but argument {param.name} of {pred.name} needs {param.type} "
                    f"(in {self.where})",
                    _arg_pos(atom, i, pos),
                )

    def _bind(self, variables: tuple[Parameter, ...], scope: dict[str, str], pos: SourcePos | None) -> dict[str, str]:
        inner = dict(scope)
        for var in variables:
            _check_type(self.domain, var.type, var.type_pos or var.pos or pos, self.where)
            inner[var.name] = var.type
        return inner

    def formula(self, node: object, scope: dict[str, str], pos: SourcePos | None = None) -> None:
        pos = getattr(node, "pos", None) or pos or self.pos
        if isinstance(node, Atom):
            self.atom(node, scope, pos)
        elif isinstance(node, Equals):
            self._term_type(node.left, scope, _arg_pos(node, 0, pos))
            self._term_type(node.right, scope, _arg_pos(node, 1, pos))
        elif isinstance(node, Not):
            self.formula(node.arg, scope, pos)
        elif isinstance(node, (And, Or)):
            for part in node.parts:
                self.formula(part, scope, pos)
        elif isinstance(node, Imply):
            self.formula(node.antecedent, scope, pos)
            self.formula(node.consequent, scope, pos)
        elif isinstance(node, (Exists, Forall)):
            self.formula(node.body, self._bind(node.variables, scope, pos), pos)
        else:
            raise TampError(f"not a formula in {self.where}: {node!r}", pos)

    def effect(self, node: object, scope: dict[str, str], pos: SourcePos | None = None) -> None:
        pos = getattr(node, "pos", None) or pos or self.pos
        if isinstance(node, Literal):
            self.atom(node.atom, scope, pos)
        elif isinstance(node, AndEffect):
            for part in node.parts:
                self.effect(part, scope, pos)
        elif isinstance(node, ForallEffect):
            self.effect(node.body, self._bind(node.variables, scope, pos), pos)
        elif isinstance(node, When):
            self.formula(node.condition, scope, pos)
            self.effect(node.body, scope, pos)
        else:
            raise TampError(f"not an effect in {self.where}: {node!r}", pos)


# ---------------------------------------------------------------------- problem


def _check_problem(problem: Problem) -> None:
    domain = problem.domain
    _check_requirements(problem.requirements, problem.positions.get("requirements"))
    if problem.domain_name is not None and problem.domain_name != domain.name:
        raise TampError(
            f"problem {problem.name} is for domain {problem.domain_name}, not {domain.name}",
            problem.positions.get("domain"),
        )
    for obj, type_name in problem.objects.items():
        pos = problem.positions.get(f"object {obj}")
        _check_type(domain, type_name, _object_type_pos(problem.positions, obj), f"object {obj}")
        if obj in domain.constants:
            raise TampError(f"object {obj} is already a constant of domain {domain.name}", pos)
    objects = problem.all_objects()
    for atom in [*problem.init, *problem.negative_init]:
        pos = atom.pos or problem.positions.get("init")
        pred = domain.predicates.get(atom.predicate)
        if pred is None:
            raise TampError(
                f"undefined predicate {atom.predicate} in :init{did_you_mean(atom.predicate, domain.predicates)}",
                atom.name_pos or pos,
            )
        if len(atom.args) != pred.arity:
            raise TampError(
                f"predicate {pred.name} takes {pred.arity} argument{'s' * (pred.arity != 1)}, got {len(atom.args)} in :init",
                pos,
            )
        for i, (arg, param) in enumerate(zip(atom.args, pred.parameters)):
            at = _arg_pos(atom, i, pos)
            if is_variable(arg):
                raise TampError(f"variable {arg} in :init; initial facts must be ground", at)
            if arg not in objects:
                raise TampError(f"undefined object {arg} in :init{did_you_mean(arg, objects)}", at)
            if not domain.is_subtype(objects[arg], param.type):
                raise TampError(
                    f"object {arg} has type {objects[arg]}, but argument {param.name} of {pred.name} needs {param.type}",
                    at,
                )
    _Context(domain, problem, problem.positions.get("goal"), "goal").formula(problem.goal, {})
    if problem.scene is not None:
        _check_scene(problem)


# ---------------------------------------------------------------------- scene


def _check_scene(problem: Problem) -> None:
    """Check a problem's scene against its objects and the file system.

    * Every movable body is named after a problem object or a domain constant (fixed
      bodies may be unnamed scenery, such as a table the domain never mentions).
    * A problem object needs a body when a registered geometric classifier decides some
      predicate about objects of its type (e.g. ``on ?a - block ?b - block`` with the
      ``on`` classifier makes every block need a body). Objects of other types (rooms,
      abstract locations) and domain constants may go without one.
    * Every mesh file exists and loads.
    """
    spec = problem.scene
    assert spec is not None
    domain = problem.domain
    objects = problem.all_objects()
    for name, body in spec.bodies.items():
        # Fixed bodies may be scenery (a table the blocks domain never names); whatever
        # the robot can move must be an object the planner reasons about.
        if name not in objects and body.movable:
            raise spec.error(
                f"movable scene body {name} is not an object of the problem or a constant of domain {domain.name}",
                body.pos,
            )
    from tamp.geometry.classifiers import PREDICATES  # the classifier registry; only geometric problems need it

    decided = [p for p in domain.predicates.values() if p.parameters and p.name in PREDICATES]
    for obj, type_name in problem.objects.items():
        if obj in spec.bodies:
            continue
        for pred in decided:
            param = next((p for p in pred.parameters if domain.is_subtype(type_name, p.type)), None)
            if param is not None:
                raise TampError(
                    f"object {obj} has no body in the scene, but predicate {pred.name} is decided geometrically "
                    f"for objects of type {param.type}",
                    problem.positions.get(f"object {obj}") or spec.pos,
                )
    for _, mesh in spec.meshes():
        _check_mesh(spec, mesh)


def _check_mesh(spec: SceneSpec, mesh: MeshSpec) -> None:
    """The mesh file exists and trimesh reads at least one triangle from it."""
    from tamp.geometry.shapes import load_mesh

    path = mesh.resolved(spec.base_dir)
    if not path.is_file():
        where = f" (looked for {path})" if str(path) != mesh.path else ""
        raise spec.error(f"mesh file {mesh.path} not found{where}", mesh.pos)
    try:
        loaded = load_mesh(str(path))
    except TampError as err:
        raise spec.error(err.message, mesh.pos) from None
    except Exception as exc:  # noqa: BLE001 - trimesh raises many kinds of errors on bad files
        raise spec.error(f"cannot load mesh {mesh.path}: {exc}", mesh.pos) from None
    if len(loaded.faces) == 0:
        raise spec.error(f"mesh file {mesh.path} has no triangles", mesh.pos)
