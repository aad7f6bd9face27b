"""The plan JSON document: what ``tamp plan --json`` writes, described by ``schema/plan.schema.json``.

:func:`plan_document` records the plan with everything needed to rerun or replay it
without tamp: domain and problem (names, files, hashes), seed, goal, planner, statistics
and, for a geometric problem, the replay data of :func:`tamp.verify.replay.replay_data`
with every file path relative to a named root. :func:`~tamp.jsonable.to_json` converts any
value to plain JSON types, so a new skill parameter (an array, a pose) cannot break the writer.
"""

from __future__ import annotations

import hashlib
import json
import os
from importlib import resources
from pathlib import Path
from typing import Any, Mapping

from tamp.jsonable import to_json
from tamp.model import Problem
from tamp.plan import Plan
from tamp.version import __version__

SCHEMA_VERSION = 2  # 1 was the unversioned Plan.to_dict() form; bump on any incompatible change
DEFAULT_SCENE_SEED = 0  # the scene a problem gets without --seed (tamp.geometry.scene_spec.DEFAULT_SEED)


def file_record(file: str | os.PathLike | None, name: str) -> dict:
    """A domain or problem file: its name, the path as given, and the SHA-256 of its bytes."""
    digest = None
    if file is not None and Path(file).is_file():
        digest = hashlib.sha256(Path(file).read_bytes()).hexdigest()
    return {"name": name, "file": None if file is None else os.fspath(file), "sha256": digest}


def plan_document(
    plan: Plan,
    problem: Problem,
    *,
    seed: int | None = None,
    domain_file: str | os.PathLike | None = None,
    problem_file: str | os.PathLike | None = None,
    planner_options: Mapping[str, Any] | None = None,
) -> dict:
    """The plan JSON of ``plan`` for ``problem``, as ``schema/plan.schema.json`` describes it."""
    domain_file = domain_file if domain_file is not None else problem.domain.file
    problem_file = problem_file if problem_file is not None else problem.file
    geometry = plan.geometry
    if geometry is not None:
        from tamp.verify.replay import relative_paths  # the geometry stack only for geometric plans

        geometry = relative_paths(geometry, None if problem_file is None else Path(problem_file).resolve().parent)
    document = {
        "schema_version": SCHEMA_VERSION,
        "tamp_version": __version__,
        "domain": file_record(domain_file, problem.domain.name),
        "problem": {**file_record(problem_file, problem.name), "instruction": problem.instruction},
        "seed": seed,
        "scene_seed": (DEFAULT_SCENE_SEED if seed is None else seed) if problem.initial_scene is not None else None,
        "goal": str(problem.goal),
        "planner": plan.planner,
        "planner_options": dict(planner_options or {}),
        "solved": plan.solved,
        "status": plan.status,
        "reason": plan.reason,
        "plan": [str(s) for s in plan.steps],
        "length": len(plan.steps),
        "stats": plan.stats.to_dict(),
        "geometry": geometry,
    }
    return to_json(document)


def write_plan_json(path: str | os.PathLike, plan: Plan, problem: Problem, **fields: Any) -> Path:
    """Write :func:`plan_document` to ``path`` (strict JSON: no NaN literals)."""
    path = Path(path)
    path.write_text(json.dumps(plan_document(plan, problem, **fields), indent=2, allow_nan=False) + "\n")
    return path


def load_schema() -> dict:
    """The JSON Schema (draft 2020-12) of the plan document."""
    return json.loads(resources.files("tamp").joinpath("schema/plan.schema.json").read_text())
