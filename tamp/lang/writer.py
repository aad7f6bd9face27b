"""Write domains and problems back as PDDL text (round-trips through the parser)."""

from __future__ import annotations

from tamp.model import Domain, Problem


def _typed(items: dict[str, str]) -> str:
    return " ".join(f"{name} - {type_name}" for name, type_name in items.items())


def _quote(text: str) -> str:
    return '"' + text.replace("\\", "\\\\").replace('"', '\\"') + '"'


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
    lines.append(")")
    return "\n".join(lines) + "\n"
