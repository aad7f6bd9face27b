"""The symbolic model: formulas, effects, domains, skills and problems."""

from tamp.model.domain import SUPPORTED_REQUIREMENTS, Domain, Predicate, Skill
from tamp.model.formulas import (
    TRUE,
    And,
    AndEffect,
    Atom,
    Effect,
    Equals,
    Exists,
    Forall,
    ForallEffect,
    Formula,
    Imply,
    Literal,
    Not,
    Or,
    Parameter,
    When,
    is_variable,
)
from tamp.model.problem import Problem

__all__ = [
    "SUPPORTED_REQUIREMENTS",
    "TRUE",
    "And",
    "AndEffect",
    "Atom",
    "Domain",
    "Effect",
    "Equals",
    "Exists",
    "Forall",
    "ForallEffect",
    "Formula",
    "Imply",
    "Literal",
    "Not",
    "Or",
    "Parameter",
    "Predicate",
    "Problem",
    "Skill",
    "When",
    "is_variable",
]
