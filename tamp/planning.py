"""``tamp.plan``: the planner registry and the symbolic search planners registered in it.

A planner is a function ``(problem, **options) -> Plan`` registered by name; LLM and
geometric planners plug into the same call.
"""

from __future__ import annotations

import inspect
import numbers
from typing import Callable

from tamp.deadline import Deadline
from tamp.errors import TampError
from tamp.grounding import GroundTask, ground
from tamp.model import Problem
from tamp.plan import Plan
from tamp.registry import Registry
from tamp.search import astar, bfs, gbfs
from tamp.search.result import SearchResult
from tamp.search.steps import enumerate_plans, steps_of  # noqa: F401  (tamp.enumerate_plans)
from tamp.stats import GroundingStats, PlanStats

PlannerFn = Callable[..., Plan]
# Plugin planners (the LLM planners) are declared as "tamp.planners" entry points in their
# package's metadata: known by name (for --help, errors and did-you-mean) without importing
# them, registered by importing their module on first use. The engine names none of them.
PLANNER_ENTRY_POINTS = "tamp.planners"
PLANNERS: Registry[PlannerFn] = Registry("planner", entry_points=PLANNER_ENTRY_POINTS)
register_planner = PLANNERS.register


def plan(problem: Problem, planner: str = "bfs", **options) -> Plan:
    """Plan with the planner registered as ``planner``; options go to that planner.

    ``time_limit`` (seconds) bounds the whole call: it becomes one :class:`~tamp.deadline.Deadline`
    here, which grounding, search, geometric verification and LLM calls share. ``seed``
    defaults to the seed the problem was loaded with (:attr:`Problem.seed`).
    """
    if options.get("time_limit") is not None:
        options["time_limit"] = Deadline.of(options["time_limit"])
    _check_options(planner, options, problem)
    return PLANNERS.get(planner)(problem, **options)


def _check_options(planner: str, options: dict, problem: Problem) -> None:
    """A :class:`TampError` naming the planner and option when ``planner`` is unknown, lacks
    an option, or an option's value has the wrong type (see :func:`_check_option_types`)."""
    signature = inspect.signature(PLANNERS.get(planner))
    try:
        signature.bind(problem, **options)
    except TypeError:
        allowed = [p for p in signature.parameters if p != "problem"]
        bad = ", ".join(sorted(set(options) - set(allowed))) or "?"
        raise TampError(f"unknown option {bad} for planner {planner} (options: {', '.join(allowed)})") from None
    _check_option_types(signature, planner, options)


_SCALARS = {"int": numbers.Integral, "float": numbers.Real, "bool": bool}  # numpy scalars pass too


def _check_option_types(signature: inspect.Signature, planner: str, options: dict) -> None:
    """An option whose annotation starts with int, float or bool (``beam: int``,
    ``retry_beam: int | None``) must be one (or None): ``NAME:beam=x`` on the command line
    is a one-line error here, not a traceback from inside the planner."""
    for name, value in options.items():
        annotation = signature.parameters[name].annotation
        text = annotation if isinstance(annotation, str) else getattr(annotation, "__name__", "")
        kind = text.split("|")[0].strip()
        if kind not in _SCALARS or value is None or isinstance(value, Deadline):
            continue
        if not isinstance(value, _SCALARS[kind]) or (kind != "bool" and isinstance(value, bool)):
            raise TampError(f"option {name} of planner {planner}: expected {kind}, got {value!r}")


def planner_spec(spec: str) -> tuple[str, dict]:
    """A planner and its options from ``name`` or ``name:key=value:key=value`` (values read
    as Python literals where they parse, else as strings): ``gbfs:heuristic=hff``, as
    ``tamp plan --planner`` and ``tamp compare --planners`` take them."""
    import ast

    name, *pairs = spec.split(":")
    options = {}
    for pair in pairs:
        key, eq, value = pair.partition("=")
        if not eq or not key.strip():
            raise TampError(f"planner {spec!r}: expected name:key=value, got {pair!r}")
        try:
            options[key.strip()] = ast.literal_eval(value.strip())
        except (ValueError, SyntaxError):
            options[key.strip()] = value.strip()
    return name.strip(), options


def geometric(problem: Problem) -> bool:
    """True when the problem carries a scene: plans must then pass geometric verification."""
    return getattr(problem, "initial_scene", None) is not None


def finish(problem: Problem, symbolic: Plan, seed: int | None, deadline: Deadline) -> Plan:
    """For a geometric problem, the first candidate plan that passes verification; else ``symbolic``.

    Verification gets what the search left of ``deadline``; an unbounded call gets
    :class:`~tamp.verify.context.VerifyOptions`' own verification budget."""
    if not geometric(problem):
        return symbolic
    from tamp.verify.context import VerifyOptions  # geometry loads only when a scene needs it
    from tamp.verify.planner import plan_with_geometry

    budget = deadline if deadline.bounded else deadline.child(VerifyOptions.time_limit)
    return plan_with_geometry(problem, symbolic, seed=problem.planning_seed(seed), time_limit=budget)


def to_plan(task: GroundTask, result: SearchResult, planner: str, grounding_seconds: float) -> Plan:
    grounding = GroundingStats(task.stats.facts, task.stats.operators, round(grounding_seconds, 6))
    stats = PlanStats(search=result.stats, grounding=grounding)
    steps = steps_of(task, result.ops) if result.ops is not None else []
    return Plan(steps, planner, result.solved, result.status, result.reason, stats)


def _timed_ground(problem: Problem, time_limit: Deadline | float | None) -> tuple[GroundTask, float, Deadline]:
    """The task, the grounding time and the call's deadline (limits count grounding too)."""
    deadline = Deadline.of(time_limit)
    before = deadline.elapsed()
    task = ground(problem)
    return task, deadline.elapsed() - before, deadline


@register_planner("bfs")
def bfs_planner(
    problem: Problem, time_limit: Deadline | float | None = None, node_limit: int | None = None, seed: int | None = None
) -> Plan:
    """Breadth-first search: a plan with the fewest skills (the fewest that pass geometric
    verification, for a problem with a scene; ``seed`` seeds the geometric sampling)."""
    task, spent, deadline = _timed_ground(problem, time_limit)
    return finish(problem, to_plan(task, bfs(task, deadline, node_limit), "bfs", spent), seed, deadline)


@register_planner("gbfs")
def gbfs_planner(
    problem: Problem,
    heuristic: str = "hff",
    time_limit: Deadline | float | None = None,
    node_limit: int | None = None,
    seed: int | None = None,
) -> Plan:
    """Greedy best-first search (fast, plans not optimal)."""
    task, spent, deadline = _timed_ground(problem, time_limit)
    result = gbfs(task, heuristic, time_limit=deadline, node_limit=node_limit)
    return finish(problem, to_plan(task, result, "gbfs", spent), seed, deadline)


@register_planner("astar")
def astar_planner(
    problem: Problem,
    heuristic: str = "hmax",
    time_limit: Deadline | float | None = None,
    node_limit: int | None = None,
    seed: int | None = None,
) -> Plan:
    """A*; optimal with the admissible ``hmax`` (the default) or ``blind``."""
    task, spent, deadline = _timed_ground(problem, time_limit)
    result = astar(task, heuristic, time_limit=deadline, node_limit=node_limit)
    return finish(problem, to_plan(task, result, "astar", spent), seed, deadline)
