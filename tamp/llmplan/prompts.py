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


# The adapter shipped with the package, trained across many domains with sampled goals and
# renamed copies (its training.json holds the command): used for any domain without its own.
GENERAL_ADAPTER = Path(__file__).resolve().parents[1] / "llm" / "adapters" / "general"


def own_adapter(problem: Problem) -> Path | None:
    """The domain's trained LoRA adapter (``<domain folder>/llm/adapter``, made by ``tamp train-llm``), if any."""
    file = getattr(problem.domain, "file", None)
    if not file:
        return None
    path = Path(file).resolve().parent / "llm" / "adapter"
    return path if (path / "adapter_config.json").is_file() else None


def general_adapter() -> Path | None:
    return GENERAL_ADAPTER if (GENERAL_ADAPTER / "adapter_config.json").is_file() else None


def adapter_path(problem: Problem) -> Path | None:
    """The adapter a local model uses for ``problem`` by default: the domain's own, else the general one."""
    return own_adapter(problem) or general_adapter()


def adapter_kind(problem: Problem, adapter: str | None) -> str:
    """``domain``, ``general`` or ``given`` (a path chosen by the caller), or ``none``."""
    if not adapter:
        return "none"
    here = Path(adapter).resolve() if Path(adapter).is_dir() else None
    if here is not None and here == (own_adapter(problem) or Path("/nonexistent")).resolve():
        return "domain"
    if here is not None and here == GENERAL_ADAPTER.resolve():
        return "general"
    return "given"


def trained_here(problem: Problem, adapter: str | None) -> bool:
    """Whether ``adapter`` (a model's attribute, live or replayed) is the domain's own: its
    ``llm/adapter``, or one whose ``training.json`` names this domain's folder as its only
    domain (``tamp train-llm DOMAIN --out ELSEWHERE``)."""
    own, folder = own_adapter(problem), adapter_folder(problem, adapter) if adapter else None
    if folder is None:
        return False
    if own is not None and Path(folder).resolve() == own.resolve():
        return True
    file = getattr(problem.domain, "file", None)
    return bool(file) and trained_on(Path(folder)) == [Path(file).resolve().parent.name]


def trained_on(folder: Path) -> list[str]:
    """The names of the domain folders an adapter was trained on (its ``training.json``), or []."""
    import json

    try:
        domains = json.loads((folder / "training.json").read_text())["data"]["domains"]
    except (OSError, ValueError, KeyError, TypeError):
        return []
    return [Path(d).name for d in domains] if isinstance(domains, list) else []


def adapter_folder(problem: Problem, adapter: str | None) -> Path | None:
    """The folder of a model's ``adapter``: the attribute itself when it is one, else (a
    replayed model names its adapter ``<folder>:<sha256 prefix>``) the domain's own adapter
    when its weights have that hash."""
    if not adapter:
        return None
    if Path(adapter).is_dir():
        return Path(adapter)
    own = adapter_path(problem)
    if own is None or ":" not in adapter:
        return None
    from tamp.llm.local import adapter_sha

    return own if adapter_sha(own).startswith(adapter.rpartition(":")[2]) else None


def adapter_shows_goals(adapter: str | Path | None) -> bool:
    """Whether the adapter was also trained on next-skill prompts that show a goal set
    (``training.json``'s ``data.goal_shown`` > 0, see :mod:`tamp.llmtrain.data`)."""
    if not adapter:
        return False
    try:
        data = json.loads((Path(adapter) / "training.json").read_text())
    except (OSError, ValueError):
        return False
    shown = data.get("data", {}).get("goal_shown", 0) if isinstance(data, dict) else 0
    return isinstance(shown, (int, float)) and shown > 0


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
    :func:`tamp.llmplan.decoding.changes_first` assumes), and no training plan is empty; zero-shot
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
