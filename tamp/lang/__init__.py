"""The PDDL-like language: lark grammar, parser, semantic checker, loader and writer."""

from tamp.lang.checker import check_domain, check_problem
from tamp.lang.loader import load_domain, load_problem
from tamp.lang.parser import parse_effect, parse_formula

__all__ = ["check_domain", "check_problem", "load_domain", "load_problem", "parse_effect", "parse_formula"]
