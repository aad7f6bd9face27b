"""Load domains and problems from a path or from PDDL text, parsed and checked.

A problem with a scene (``(:scene ...)`` or ``(:scene-file "name.scene")``) is also
sampled into its initial geometric state, and its symbolic initial state is computed from
that scene when it has no ``:init``.
"""

from __future__ import annotations

import os
from pathlib import Path
from typing import TYPE_CHECKING

from tamp.errors import SourcePos, TampError
from tamp.lang.checker import check_domain, check_problem
from tamp.lang.parser import parse_domain, parse_problem, parse_scene
from tamp.model import Domain, Problem

if TYPE_CHECKING:  # the geometry model loads only for problems with a scene
    from tamp.geometry.scene_spec import SceneSpec


def read_source(path_or_text: str | os.PathLike) -> tuple[str, str | None]:
    """Return ``(text, file name or None)``. A string holding ``(`` is PDDL text."""
    if isinstance(path_or_text, os.PathLike) or "(" not in str(path_or_text):
        path = Path(path_or_text)
        try:
            raw = path.read_bytes()
        except OSError as exc:
            raise TampError(f"cannot read file: {exc.strerror}", file=str(path)) from None
        return _decode(raw, str(path)), str(path)
    return str(path_or_text), None


def _decode(raw: bytes, file: str) -> str:
    try:
        return raw.decode("utf-8-sig")
    except UnicodeDecodeError as exc:
        line = raw.count(b"\n", 0, exc.start) + 1
        column = exc.start - (raw.rfind(b"\n", 0, exc.start) + 1) + 1
        raise TampError("file is not UTF-8 text", SourcePos(file, line, column)) from None


def load_domain(path_or_text: str | os.PathLike) -> Domain:
    """Parse and check a domain from a file path or PDDL text."""
    text, file = read_source(path_or_text)
    domain = parse_domain(text, file)
    domain.source = text
    return check_domain(domain)


def load_problem(
    path_or_text: str | os.PathLike, domain: Domain | str | os.PathLike, seed: int | None = None
) -> Problem:
    """Parse and check a problem (path or text) against a domain (object, path or text).

    When the problem has a scene, ``problem.scene`` is its :class:`SceneSpec` and
    ``problem.initial_scene`` the instance sampled with ``seed`` (``None``: the spec's
    default seed, so loading is reproducible); ``problem.seed`` keeps it, and planners use it
    unless given their own (:meth:`Problem.planning_seed`). Without an ``:init`` section, ``problem.init``
    is computed from that instance by the predicate classifiers; a written ``:init`` is
    kept as it is (:func:`tamp.geometry.initial_state.check_init_matches_scene` compares).
    """
    if not isinstance(domain, Domain):
        domain = load_domain(domain)
    text, file = read_source(path_or_text)
    problem = parse_problem(text, domain, file)
    problem.source = text
    problem.seed = seed
    if problem.scene is not None:
        problem.scene.source = text
    elif problem.scene_file is not None:
        problem.scene = _read_scene_file(problem)
    check_problem(problem)
    if problem.scene is not None:
        from tamp.geometry.initial_state import instantiate_scene  # the classifiers pull in trimesh and fcl

        instantiate_scene(problem, seed)
    return problem


def _read_scene_file(problem: Problem) -> SceneSpec:
    """Parse the ``:scene-file`` named by a problem, relative to the problem's folder."""
    assert problem.scene_file is not None
    pos = problem.positions.get("scene-file path")
    name = Path(problem.scene_file)
    path = name if name.is_absolute() or problem.file is None else Path(problem.file).parent / name
    try:
        raw = path.read_bytes()
    except OSError as exc:
        raise TampError(f"cannot read scene file {problem.scene_file}: {exc.strerror}", pos, source=problem.source) from None
    return parse_scene(_decode(raw, str(path)), str(path))
