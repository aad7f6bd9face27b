"""Load domains and problems from a path or from PDDL text, parsed and checked."""

from __future__ import annotations

import os
from pathlib import Path

from tamp.errors import SourcePos, TampError
from tamp.lang.checker import check_domain, check_problem
from tamp.lang.parser import parse_domain, parse_problem
from tamp.model import Domain, Problem


def read_source(path_or_text: str | os.PathLike) -> tuple[str, str | None]:
    """Return ``(text, file name or None)``. A string holding ``(`` is PDDL text."""
    if isinstance(path_or_text, os.PathLike) or "(" not in str(path_or_text):
        path = Path(path_or_text)
        try:
            raw = path.read_bytes()
        except OSError as exc:
            raise TampError(f"cannot read file: {exc.strerror}", file=str(path)) from None
        try:
            text = raw.decode("utf-8-sig")
        except UnicodeDecodeError as exc:
            line = raw.count(b"\n", 0, exc.start) + 1
            column = exc.start - (raw.rfind(b"\n", 0, exc.start) + 1) + 1
            raise TampError("file is not UTF-8 text", SourcePos(str(path), line, column)) from None
        return text, str(path)
    return str(path_or_text), None


def load_domain(path_or_text: str | os.PathLike) -> Domain:
    """Parse and check a domain from a file path or PDDL text."""
    text, file = read_source(path_or_text)
    domain = parse_domain(text, file)
    domain.source = text
    return check_domain(domain)


def load_problem(path_or_text: str | os.PathLike, domain: Domain | str | os.PathLike) -> Problem:
    """Parse and check a problem (path or text) against a domain (object, path or text)."""
    if not isinstance(domain, Domain):
        domain = load_domain(domain)
    text, file = read_source(path_or_text)
    problem = parse_problem(text, domain, file)
    problem.source = text
    return check_problem(problem)
