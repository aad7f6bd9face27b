"""Validate a plan by simulating it on the lifted model (independent of grounding and search)."""

from __future__ import annotations

from dataclasses import dataclass, field
from itertools import product

from tamp.errors import TampError, did_you_mean
from tamp.model import (
    And,
    AndEffect,
    Atom,
    Equals,
    Exists,
    Forall,
    ForallEffect,
    Imply,
    Literal,
    Not,
    Or,
    Problem,
    When,
)
from tamp.plan import Plan, Step, parse_plan

State = frozenset[tuple[str, ...]]


@dataclass
class ValidationResult:
    """``valid``, or the first failing step (1-based; ``len(plan) + 1`` for an unmet goal) and why."""

    valid: bool
    failed_step: int | None = None
    step: str | None = None
    reason: str = ""
    unmet: list[str] = field(default_factory=list)
    final_state: list[str] = field(default_factory=list)

    def __bool__(self) -> bool:
        return self.valid

    def message(self) -> str:
        if self.valid:
            return "plan valid"
        where = f"step {self.failed_step} {self.step}" if self.step else "after the last step"
        return f"{where}: {self.reason}"


def _atom(atom: Atom, binding: dict[str, str]) -> tuple[str, ...]:
    return (atom.predicate, *(binding.get(a, a) for a in atom.args))


def _show(atom: tuple[str, ...]) -> str:
    return "(" + " ".join(atom) + ")"


class Evaluator:
    """Truth of formulas (with a variable binding) in a state of ground atom tuples, for a problem's objects."""

    def __init__(self, problem: Problem) -> None:
        self.problem = problem

    def holds(self, node, state: State, binding: dict[str, str]) -> bool:
        if isinstance(node, Atom):
            return _atom(node, binding) in state
        if isinstance(node, Equals):
            return binding.get(node.left, node.left) == binding.get(node.right, node.right)
        if isinstance(node, Not):
            return not self.holds(node.arg, state, binding)
        if isinstance(node, And):
            return all(self.holds(p, state, binding) for p in node.parts)
        if isinstance(node, Or):
            return any(self.holds(p, state, binding) for p in node.parts)
        if isinstance(node, Imply):
            return not self.holds(node.antecedent, state, binding) or self.holds(node.consequent, state, binding)
        if isinstance(node, (Exists, Forall)):
            test = any if isinstance(node, Exists) else all
            return test(self.holds(node.body, state, b) for b in self.bindings(node.variables, binding))
        raise TampError(f"not a formula: {node!r}")

    def bindings(self, variables, binding):
        domains = [self.problem.objects_of_type(v.type) for v in variables]
        for values in product(*domains):
            yield {**binding, **dict(zip((v.name for v in variables), values))}

    def unmet(self, node, state: State, binding: dict[str, str]) -> list[str]:
        """The false literals of a conjunction (or the whole subformula when not conjunctive)."""
        if isinstance(node, And):
            return [u for p in node.parts for u in self.unmet(p, state, binding)]
        if self.holds(node, state, binding):
            return []
        if isinstance(node, Atom):
            return [_show(_atom(node, binding))]
        if isinstance(node, Not) and isinstance(node.arg, Atom):
            return [f"(not {_show(_atom(node.arg, binding))})"]
        return [_substitute(str(node), binding)]

    def effects(self, node, state: State, binding, adds: set, dels: set) -> None:
        if isinstance(node, Literal):
            (dels if node.negated else adds).add(_atom(node.atom, binding))
        elif isinstance(node, AndEffect):
            for part in node.parts:
                self.effects(part, state, binding, adds, dels)
        elif isinstance(node, ForallEffect):
            for inner in self.bindings(node.variables, binding):
                self.effects(node.body, state, inner, adds, dels)
        elif isinstance(node, When):
            if self.holds(node.condition, state, binding):
                self.effects(node.body, state, binding, adds, dels)


def _substitute(text: str, binding: dict[str, str]) -> str:
    for var in sorted(binding, key=len, reverse=True):
        text = text.replace(var, binding[var])
    return text


def simulate(problem: Problem, steps: list[Step] | Plan | str) -> tuple[list[State], ValidationResult]:
    """The states along the plan (initial state first) and the validation verdict."""
    if isinstance(steps, Plan):
        steps = steps.steps
    elif isinstance(steps, str):
        steps = parse_plan(steps)
    ev = Evaluator(problem)
    state: State = frozenset((a.predicate, *a.args) for a in problem.init)
    states = [state]
    objects = problem.all_objects()
    domain = problem.domain
    for number, step in enumerate(steps, 1):
        fail = lambda reason, unmet=(): ValidationResult(False, number, str(step), reason, list(unmet))  # noqa: E731
        skill = domain.skills.get(step.skill)
        if skill is None:
            return states, fail(f"unknown skill {step.skill}{did_you_mean(step.skill, domain.skills)}")
        if len(step.args) != skill.arity:
            return states, fail(f"{skill.name} takes {skill.arity} arguments, got {len(step.args)}")
        for arg, param in zip(step.args, skill.parameters):
            if arg not in objects:
                return states, fail(f"unknown object {arg}{did_you_mean(arg, objects)}")
            if not domain.is_subtype(objects[arg], param.type):
                return states, fail(f"{arg} is a {objects[arg]}, but {param.name} of {skill.name} needs {param.type}")
        binding = {p.name: a for p, a in zip(skill.parameters, step.args)}
        if not ev.holds(skill.precondition, state, binding):
            unmet = ev.unmet(skill.precondition, state, binding)
            return states, fail("precondition not satisfied: " + " ".join(unmet), unmet)
        adds: set = set()
        dels: set = set()
        ev.effects(skill.effect, state, binding, adds, dels)
        state = (state - dels) | adds
        states.append(state)
    final = sorted(_show(a) for a in state)
    if not ev.holds(problem.goal, state, {}):
        unmet = ev.unmet(problem.goal, state, {})
        result = ValidationResult(False, len(steps) + 1, None, "goal not satisfied: " + " ".join(unmet), unmet, final)
        return states, result
    return states, ValidationResult(True, final_state=final)


def validate(problem: Problem, plan: Plan | list[Step] | str) -> ValidationResult:
    """Check that ``plan`` is executable from the initial state and reaches the goal."""
    return simulate(problem, plan)[1]
