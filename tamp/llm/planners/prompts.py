"""Text2Motion-style prompts: objects, object relationships, instruction, then the asked-for part.

Few-shot examples live beside the domain, in ``<domain folder>/llm/fewshot.json``::

    {"examples": [{"objects": [...], "relationships": ["on(red, table)", ...],
                   "instruction": "...", "goals": [["on(red, rack)"]],
                   "plan": ["pick(red)", "place(red, rack)"]}, ...]}

A prompt is the examples rendered in the format below, then the current task with the
final line left open for the model::

    Available scene objects: ['table', 'rack', 'red']
    Object relationships: ['on(red, table)', 'handempty()']
    Human instruction: Put the red box on the rack.
    Goal predicate set: [['on(red, rack)']]
    Robot action sequence: ['pick(red)', 'place(red, rack)', 'done()']
"""

from __future__ import annotations

import json
from dataclasses import dataclass, field
from pathlib import Path

from tamp.model import Problem

HEADER = (
    "You are a robot task planner. Given the scene objects, their relationships and a human "
    "instruction, answer with Python lists of predicates and robot skills.\n\n"
)


@dataclass
class FewShot:
    header: str = HEADER
    examples: list[dict] = field(default_factory=list)
    source: str = ""


def fewshot_path(problem: Problem) -> Path | None:
    file = getattr(problem.domain, "file", None)
    if not file:
        return None
    path = Path(file).resolve().parent / "llm" / "fewshot.json"
    return path if path.exists() else None


def load_fewshot(problem: Problem, examples: str | Path | FewShot | None = None) -> FewShot:
    """The few-shot examples: ``examples`` (a path or :class:`FewShot`), else the domain's file, else none."""
    if isinstance(examples, FewShot):
        return examples
    path = Path(examples) if examples is not None else fewshot_path(problem)
    if path is None:
        return FewShot()
    data = json.loads(Path(path).read_text())
    return FewShot(data.get("header", HEADER), list(data.get("examples", [])), str(path))


def _lst(items) -> str:
    return "[" + ", ".join(repr(str(i)) for i in items) + "]"


def _sets(sets) -> str:
    return "[" + ", ".join(_lst(s) for s in sets) + "]"


def scene_block(objects, relationships, instruction: str) -> str:
    return (
        f"Available scene objects: {_lst(objects)}\n"
        f"Object relationships: {_lst(relationships)}\n"
        f"Human instruction: {instruction}\n"
    )


def _example(ex: dict, mode: str, with_goals: bool) -> str:
    text = scene_block(ex.get("objects", []), ex.get("relationships", []), ex.get("instruction", ""))
    goals = ex.get("goals", [])
    if mode == "goals":
        return text + f"Goal predicate set: {_sets(goals)}\n"
    pre = f"Goal predicate set: {_sets(goals)}\n" if with_goals else ""
    plan = list(ex.get("plan", []))
    if not plan or plan[-1] != "done()":
        plan.append("done()")  # every example plan ends with the stop skill SayCan scores
    return text + pre + f"Robot action sequence: {_lst(plan)}\n"


def build(fewshot: FewShot, mode: str, objects, relationships, instruction: str, *, goals=None, executed=None,
          order: list[int] | None = None) -> str:  # fmt: skip
    """The prompt for ``mode``: ``goals`` (predict goal sets) or ``plan`` (the action sequence).

    The returned text ends where the model's answer starts: after ``[`` for goal sets and
    for a plan, or after the already executed actions of a plan (``['pick(red)'``), where
    the next option is scored as the list's continuation (see :func:`next_options`).
    ``goals`` (predicted goal sets) are shown before the plan, in the examples too.
    ``order`` permutes the few-shot examples (hierarchical planning's prompt variation).
    """
    exs = fewshot.examples
    if order is not None:
        exs = [exs[i] for i in order if 0 <= i < len(exs)]
    with_goals = bool(goals)
    text = fewshot.header + "".join(_example(ex, mode, with_goals) + "\n" for ex in exs)
    text += scene_block(objects, relationships, instruction or "")
    if mode == "goals":
        return text + "Goal predicate set: ["
    pre = f"Goal predicate set: {_sets(goals)}\n" if with_goals else ""
    done = ", ".join(repr(str(e)) for e in (executed or []))
    return text + pre + "Robot action sequence: [" + done


def may_stop(executed, applicable: int) -> bool:
    """Whether ``done()`` is an option after the ``executed`` steps: not before the first one
    unless no skill applies. An instruction asks for a change (as
    :func:`tamp.llm.planners.decoding.changes_first` assumes), and no training plan is empty; zero-shot
    on the dev domains of ``benchmarks/llm_new_domains.py``, SayCan gave ``done()`` 0.5-0.9995
    of the mass at the first step and returned an empty plan for all but 1 of 107 rows."""
    return bool(executed) or applicable == 0


def next_options(executed, texts: list[str], done: bool = True) -> list[str]:
    """The continuations scored for the next action after a ``plan`` prompt: ``'skill'``
    (``, 'skill'`` after the first action) per option, and ``'done()'`` for done where it
    may be chosen (:func:`may_stop`)."""
    sep = ", " if executed else ""
    out = [f"{sep}{t!r}" for t in texts]
    return [*out, f"{sep}'done()'"] if done and may_stop(executed, len(texts)) else out
