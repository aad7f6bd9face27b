"""Joint-space motion planning with OMPL, and straight-line Cartesian segments.

The planner knows nothing about robots or scenes: it takes a validity callable
``valid(q) -> bool`` over joint vectors (plus, optionally, ``valid_batch(Q) -> bool
array`` and ``explain(q) -> str | None`` for failure messages), so any checker plugs in
(``tamp.geometry.collision.CollisionWorld`` in practice, a synthetic box in the tests).

:func:`plan_motion` follows OMPL's separation of concerns, all of it in
:func:`_ompl_solve`, the only function here that touches OMPL:

* state space -- ``RealVectorStateSpace(dof)`` bounded by the joint limits;
* validity checker -- the callable, with OMPL's motion-checking resolution set so that
  edge checks are at most ``edge_step`` rad apart in every joint (see :func:`_ompl_solve`
  for the conversion); with ``valid_batch`` and a planner that only asks whole-edge
  questions, a motion validator checks each edge's states in batch calls instead of one
  callback per state, coarse states first so that a blocked edge is rejected cheaply;
  edges are checked at ``search_step`` while searching and simplifying, the returned
  path at ``edge_step`` afterwards (see below);
* problem definition -- start and goal states (through ``SimpleSetup``);
* planner -- any class of ``ompl.geometric`` chosen by name (``RRTConnect`` by default).

Before OMPL is asked, the start and goal are checked (so a failure names what collides)
and the joint-space straight line is tried, in ``valid_batch`` calls when given: in a
tabletop scene most queries between nearby poses are free, and a straight line is both
the fastest answer and the shortest path.

Edge resolution. Two waypoints that are both free do not make the edge between them free:
with edges checked every 0.05 rad a finger was once returned 0.3 mm inside the rack
between two valid waypoints. Every edge (OMPL's, the simplifier's shortcuts, the straight
line, Cartesian legs) of a returned path is checked with at most :data:`EDGE_STEP` rad
per joint between checked states (:func:`densify` of the returned waypoints) before it is
returned; a sampling planner's path that fails that check is planned again with every
edge check at that step, and a Cartesian path that fails it is rejected. Discrete checks
certify nothing between their states: a fingertip moves up to ~2 cm per 0.005 rad of
every joint, and a 0.3 mm graze was seen between states 0.01 rad apart; the step is as
fine as the planning budget allows.

OMPL 2 (nanobind bindings) specifics, found out on ompl 2.0.1:

* Leak warnings. nanobind prints "nanobind: leaked N instances!" at interpreter exit
  for every OMPL object still alive then. The bindings expose no switch to turn that
  off (no ``set_leak_warnings`` in any ``ompl`` submodule; nanobind's switch is C++-only
  and lives in the extension's own internals). So :func:`_ompl_solve` owns every OMPL
  object it makes and returns only numpy arrays and strings: once it returns, nothing
  of OMPL is alive and nothing is reported. If the validity callable raises, the
  frames in the traceback are cleared before the exception propagates, since they
  would otherwise keep the OMPL objects alive until exit.
* Seeding. ``ompl.util.RNG.setSeed`` re-seeds OMPL's global seed generator, from which
  every RNG constructed afterwards (the planner's samplers, the path simplifier) draws
  its seed. The call works at any time, even after RNGs exist, although OMPL then logs
  a misleading "Random number generation already started" error: we mute the log around
  the call. Because every OMPL object here is built afresh after the seed is set, the
  same seed gives the same path, within one process and across processes. There is
  no per-planner seed in the bindings. The limits (checked on ompl 2.0.1): planners
  that stop at their first solution and run on one thread are deterministic
  (RRTConnect, RRT, KPIECE1, BKPIECE1, LBKPIECE1; FMT and BFMT when they finish
  within the time limit); anytime planners (RRTstar, BITstar, AORRTC, ...) refine
  until the time limit, so how far they get depends on the machine's speed; PRM grows
  its roadmap while a second thread checks for a solution, so its path depends on
  thread timing. ``seed=None`` leaves OMPL's seed generator as it is (after a seeded
  call, unseeded calls continue that call's deterministic seed sequence).
* OMPL's console output is set to warnings and errors only when this module is
  imported (``ompl.util.setLogLevel(LOG_WARN)``).
* Python callables as planner termination conditions: PRM evaluates the condition on a
  helper thread while ``solve`` holds the GIL, which deadlocks. The single-threaded
  planners (:data:`COUNTED_PLANNERS`) evaluate it in the solving thread, where it works;
  that is how a query's budget can be a number of checked states instead of seconds
  (``check_limit``, below). Every other planner gets its time limit as plain seconds.

Budgets. A wall-clock limit makes the answer depend on the machine's load: with 1 s per
query, an instruction-suite row (te-l3, docs/experiments.md) was solved on an idle machine and unsolved
with two busy processes beside it: queries that fit in a second on an idle core ran out of
it on a loaded one.
``check_limit`` ends a counted planner's search after that many checked states (single
and batched checks alike), so a seeded query gives the same answer on an idle machine
and a loaded one; ``time_limit`` stays as the wall-clock cap.
"""

from __future__ import annotations

import math
import time
import traceback
from dataclasses import dataclass
from functools import lru_cache
from typing import Any, Callable, Sequence

import numpy as np
from ompl import base as ob
from ompl import geometric as og
from ompl import util as ou

from tamp.errors import TampError
from tamp.geometry.dls import dls_delta
from tamp.geometry.transforms import rotation_exp, rotation_log

Validity = Callable[[np.ndarray], bool]
BatchValidity = Callable[[np.ndarray], np.ndarray]
Explain = Callable[[np.ndarray], "str | None"]

# OMPL logs every solve at INFO level ("RRTConnect: Created 42 states ..."): users see
# warnings and errors only.
ou.setLogLevel(ou.LOG_WARN)

#: Largest per-joint step (rad) between the checked states of a returned path's edges.
EDGE_STEP = 0.005
#: The step of a sampling planner's own edge checks, search and simplification: most
#: edges they accept never reach the returned path, which is checked at EDGE_STEP.
SEARCH_STEP = 0.05
#: Edge checks look at every COARSE-th state first: a blocked edge is usually rejected
#: there, at a tenth of the cost; a free edge costs the same checks either way.
COARSE = 10

#: Cartesian segments: largest allowed distance of a waypoint's tcp from the line (m),
#: and of its orientation from the interpolated one (rad).
CARTESIAN_POSITION_TOLERANCE = 0.005
CARTESIAN_ANGLE_TOLERANCE = 0.05


@dataclass
class MotionResult:
    """The outcome of a motion query.

    ``path`` is K x dof with the start and goal included and consecutive waypoints at
    most ``resolution`` rad apart in every joint; every edge between waypoints was
    checked valid at most ``edge_step`` rad apart in every joint.
    ``status`` is one of "solved", "start-invalid", "goal-invalid", "no-path", "timeout"
    (Cartesian segments: "solved", "start-invalid", "blocked", "ik-failed",
    "deviation", "joint-jump"), and ``reason`` says why in words. ``straight_line`` is
    true when the joint-space straight line was free and no sampling planner ran.
    ``length`` is the joint-space (Euclidean) length of ``path``, 0 without a path.
    """

    path: np.ndarray | None
    status: str
    reason: str
    planner: str
    seconds: float
    length: float = 0.0
    straight_line: bool = False

    @property
    def solved(self) -> bool:
        return self.status == "solved"

    def __bool__(self) -> bool:
        return self.solved


# ---------------------------------------------------------------------- helpers


def path_length(path: np.ndarray | None) -> float:
    """Joint-space length: the sum of the Euclidean lengths of the segments."""
    if path is None or len(path) < 2:
        return 0.0
    return float(np.linalg.norm(np.diff(path, axis=0), axis=1).sum())


def interpolate(waypoints: np.ndarray, resolution: float) -> np.ndarray:
    """Subdivide each segment into ``ceil(euclidean length / resolution)`` equal steps.

    Since no joint moves more than the Euclidean step, no joint moves more than
    ``resolution`` between consecutive waypoints; the result lies on the input's edges,
    so an edge check of the input covers it.
    """
    waypoints = np.asarray(waypoints, dtype=float)
    pieces = [waypoints[:1]]
    for a, b in zip(waypoints[:-1], waypoints[1:]):
        n = max(1, math.ceil(float(np.linalg.norm(b - a)) / resolution - 1e-9))
        t = np.arange(1, n + 1, dtype=float)[:, None] / n
        pieces.append(a + t * (b - a))
    return np.concatenate(pieces)


def densify(waypoints: np.ndarray, max_step: float = EDGE_STEP) -> np.ndarray:
    """Subdivide each segment into ``ceil(max joint change / max_step)`` equal steps.

    Unlike :func:`interpolate` (Euclidean steps, OMPL's count), the step bound is per
    joint, the measure edge checking promises; the waypoints are kept.
    """
    waypoints = np.asarray(waypoints, dtype=float)
    if len(waypoints) < 2:
        return waypoints.copy()
    deltas = np.diff(waypoints, axis=0)
    counts = _step_counts(waypoints, max_step)
    # One vectorised pass: for every output state, its segment and its fraction along it.
    seg = np.repeat(np.arange(len(deltas)), counts)
    first = np.cumsum(counts) - counts
    t = (np.arange(len(seg)) - first[seg] + 1) / counts[seg]
    return np.concatenate([waypoints[:1], waypoints[seg] + t[:, None] * deltas[seg]])


def _step_counts(waypoints: np.ndarray, max_step: float) -> np.ndarray:
    """How many equal steps :func:`densify` divides each segment into (at least one)."""
    return np.maximum(1, np.ceil(np.abs(np.diff(waypoints, axis=0)).max(axis=1) / max_step - 1e-9).astype(int))


def _states_valid(states: np.ndarray, valid: Validity, valid_batch: BatchValidity | None) -> bool:
    """True when every row is valid; every COARSE-th row is asked first (cheap rejection)."""
    if len(states) == 0:
        return True
    coarse = np.zeros(len(states), dtype=bool)
    coarse[COARSE - 1 :: COARSE] = True
    coarse[-1] = True
    for part in (states[coarse], states[~coarse]):
        if len(part) == 0:
            continue
        if valid_batch is not None:
            if not np.asarray(valid_batch(part), dtype=bool).all():
                return False
        elif not all(bool(valid(q)) for q in part):
            return False
    return True


def first_invalid_edge(
    path: np.ndarray, valid: Validity, valid_batch: BatchValidity | None = None, max_step: float = EDGE_STEP
) -> int | None:
    """Index ``i`` of the first edge ``path[i] -> path[i + 1]`` with an invalid state when
    checked every ``max_step`` rad per joint (both ends included), or None if all are free."""
    path = np.asarray(path, dtype=float)
    states = densify(path, max_step)
    ok = _all_valid(states, valid, valid_batch)
    if ok.all():
        return None
    bad = int(np.flatnonzero(~ok)[0])  # state k > 0 lies on the first edge whose steps reach k
    return 0 if bad == 0 else int(np.searchsorted(np.cumsum(_step_counts(path, max_step)), bad))


def _all_valid(path: np.ndarray, valid: Validity, valid_batch: BatchValidity | None) -> np.ndarray:
    """Validity of every row, in one batch call when a batch checker is given."""
    if valid_batch is not None:
        return np.asarray(valid_batch(path), dtype=bool).reshape(len(path))
    return np.fromiter((bool(valid(q)) for q in path), dtype=bool, count=len(path))


def _describe(what: str, q: np.ndarray, lower: np.ndarray, upper: np.ndarray, explain: Explain | None) -> str:
    """Why ``q`` is rejected: the joint limit it breaks, or the contact ``explain`` names."""
    low = np.flatnonzero(q < lower)
    high = np.flatnonzero(q > upper)
    if low.size or high.size:
        j = int(low[0]) if low.size else int(high[0])
        rel, bound = ("<", lower[j]) if low.size else (">", upper[j])
        return f"{what} configuration outside the joint limits: joint {j} = {q[j]:.4f} {rel} {bound:.4f}"
    detail = explain(q) if explain is not None else None
    return f"{what} configuration in collision: {detail}" if detail else f"{what} configuration is invalid"


def _in_limits(q: np.ndarray, lower: np.ndarray, upper: np.ndarray) -> bool:
    return bool(np.all(q >= lower) and np.all(q <= upper))


# ---------------------------------------------------------------------- OMPL


@lru_cache(maxsize=1)
def available_planners() -> tuple[str, ...]:
    """Names of the geometric planners the installed OMPL bindings provide."""
    return tuple(
        sorted(
            name
            for name in dir(og)
            if isinstance(getattr(og, name), type) and issubclass(getattr(og, name), ob.Planner)
        )
    )


def _planner_class(name: str) -> Any:
    if name not in available_planners():
        raise TampError(f"unknown motion planner {name!r}; available: {', '.join(available_planners())}")
    return getattr(og, name)


def _seed_ompl(seed: int) -> None:
    """Re-seed OMPL's global seed generator (see the module docstring).

    OMPL rejects 0 and logs an error when RNGs already exist although the new seed does
    take effect; the log is muted for this call only.
    """
    level = ou.getLogLevel()
    ou.setLogLevel(ou.LOG_NONE)
    try:
        ou.RNG.setSeed(int(seed) % 4_294_967_295 + 1)  # 1 .. 2**32 - 1
    finally:
        ou.setLogLevel(level)


# Planners (and the path simplifier) that only ever call checkMotion(s1, s2). The
# other overload, checkMotion(s1, s2, lastValid), is not overridable from Python in
# ompl 2.0.1: the bindings' trampoline answers it with checkMotion(s1, s2) and leaves
# lastValid unset, which KPIECE-style planners rely on. They keep OMPL's own
# DiscreteMotionValidator (one callback per state).
_TWO_STATE_MOTION_PLANNERS = frozenset({"RRTConnect", "RRT", "RRTstar", "PRM", "PRMstar"})

#: Planners that search on the calling thread and stop at their first solution: a
#: ``check_limit`` (a Python termination condition counting checked states) applies to them.
COUNTED_PLANNERS = frozenset({"RRTConnect", "RRT", "KPIECE1", "BKPIECE1", "LBKPIECE1"})


class _BatchMotionValidator(ob.MotionValidator):
    """Checks an edge's states in (at most two) ``valid_batch`` calls.

    The states are :func:`densify`'s: ``ceil(max joint change / step)`` equal steps, the
    first state excluded (it is in the tree already, so valid), the coarse ones asked
    first. Batched calls per edge cost far less than one Python callback per state.
    """

    def __init__(self, si: Any, dof: int, step: float, valid_batch: BatchValidity) -> None:
        super().__init__(si)  # OMPL keeps a raw pointer to si: no reference cycle
        self._dof = dof
        self._step = step
        self._valid_batch = valid_batch

    def checkMotion(self, s1: Any, s2: Any) -> bool:  # noqa: N802 (OMPL's name)
        a = np.fromiter((s1[j] for j in range(self._dof)), dtype=float, count=self._dof)
        b = np.fromiter((s2[j] for j in range(self._dof)), dtype=float, count=self._dof)
        del s1, s2
        # densify(np.stack([a, b]), step)[1:] written out: this runs for every edge the planner
        # and the simplifier ask about, where numpy's per-call overhead is most of the cost.
        n = max(1, math.ceil(float(np.abs(b - a).max()) / self._step - 1e-9))
        states = a + (np.arange(1, n + 1) / n)[:, None] * (b - a)
        return _states_valid(states, _no_single, self._valid_batch)


def _no_single(q: np.ndarray) -> bool:
    raise AssertionError("the batch motion validator checks in batches only")


def _joint_box(lower: np.ndarray, upper: np.ndarray) -> Any:
    """OMPL's state space: the joint box."""
    space = ob.RealVectorStateSpace(len(lower))
    bounds = ob.RealVectorBounds(len(lower))
    for j in range(len(lower)):
        bounds.setLow(j, float(lower[j]))
        bounds.setHigh(j, float(upper[j]))
    space.setBounds(bounds)
    return space


def _run_solve(setup: Any, time_limit: float, check_limit: int | None, checked: list[int]) -> Any:
    """``setup.solve`` until ``time_limit`` seconds, or (``check_limit``) that many checked states."""
    if check_limit is None:
        return setup.solve(float(time_limit))
    end = time.perf_counter() + float(time_limit)
    budget = int(check_limit)
    ptc = ob.PlannerTerminationCondition(lambda: checked[0] >= budget or time.perf_counter() >= end)
    status = setup.solve(ptc)
    del ptc
    return status


def _simplify(si: Any, path: Any) -> None:
    """Shorten ``path`` in place with fixed passes, not a time budget, so a seeded result
    does not depend on the machine's speed. reduceVertices drops vertices that can be
    skipped; ropeShortcutPath pulls the path tight through points *along* its segments
    (measured on the motion benchmark: ~40 % shorter paths than vertex-only shortcutting in
    about the same time, and ~6x faster than simplifyMax, whose B-spline smoothing and
    repair passes cost many more checks). A second reduceVertices after the rope pass made
    blocked queries ~12 % slower (median CPU 16.3 -> 14.4 ms without it) for paths ~3 %
    shorter (2.57 vs 2.64 rad): dropped."""
    simplifier = og.PathSimplifier(si)
    simplifier.reduceVertices(path)
    simplifier.ropeShortcutPath(path)


def _ompl_solve(
    valid: Validity,
    start: np.ndarray,
    goal: np.ndarray,
    lower: np.ndarray,
    upper: np.ndarray,
    planner: str,
    time_limit: float,
    step: float,
    seed: int | None,
    simplify: bool,
    valid_batch: BatchValidity | None = None,
    check_limit: int | None = None,
) -> tuple[np.ndarray | None, str, float, int]:
    """Plan with OMPL, checking edges every ``step`` rad per joint; return the
    (simplified, not yet interpolated) waypoints, OMPL's status name
    (``EXACT_SOLUTION``, ``TIMEOUT``, ...), the seconds ``solve`` took and the states it
    checked. ``check_limit`` (for :data:`COUNTED_PLANNERS`) ends the search after that many
    checked states, ``time_limit`` after that many seconds, whichever comes first. Every
    OMPL object lives and dies inside this call."""
    planner_cls = _planner_class(planner)
    if seed is not None:
        _seed_ompl(seed)  # before any OMPL object that owns an RNG is made
    dof = len(start)
    space = _joint_box(lower, upper)

    # Validity checker: OMPL hands us a state; the user's callable gets a numpy vector.
    checked = [0]  # states checked by the search (and the simplifier), single and batched

    def check(state: Any) -> bool:
        q = np.fromiter((state[j] for j in range(dof)), dtype=float, count=dof)
        del state  # a traceback through this frame must not keep an OMPL object alive
        checked[0] += 1
        return bool(valid(q))

    def check_batch(states: np.ndarray) -> np.ndarray:
        checked[0] += len(states)
        return valid_batch(states)

    setup = og.SimpleSetup(space)
    setup.setStateValidityChecker(check)
    si = setup.getSpaceInformation()
    # OMPL's own validator (kept by the KPIECE family) checks an edge of Euclidean length
    # L at ceil(L / (r * extent)) steps, r being the resolution as a fraction of the
    # space's maximum extent: r = step / extent makes every step at most `step` long in
    # L2, hence in every joint. The batch validator bounds the step per joint directly
    # (fewer states for the same promise).
    si.setStateValidityCheckingResolution(step / space.getMaximumExtent())
    if valid_batch is not None and planner in _TWO_STATE_MOTION_PLANNERS:
        si.setMotionValidator(_BatchMotionValidator(si, dof, step, check_batch))

    # Problem definition: start and goal.
    s, g = space.allocState(), space.allocState()
    for j in range(dof):
        s[j] = float(start[j])
        g[j] = float(goal[j])
    setup.setStartAndGoalStates(s, g)

    # Planner, made last: its RNG seeds come from the generator seeded above.
    setup.setPlanner(planner_cls(si))
    solve_start = time.perf_counter()
    status = _run_solve(setup, time_limit, check_limit if planner in COUNTED_PLANNERS else None, checked)
    solve_seconds = time.perf_counter() - solve_start
    solve_checks = checked[0]
    status_name = status.getStatus().name
    if not setup.haveExactSolutionPath():
        return None, status_name, solve_seconds, solve_checks
    path = setup.getSolutionPath()
    if simplify:
        _simplify(si, path)
    waypoints = np.array([[st[j] for j in range(dof)] for st in path.getStates()], dtype=float)
    return waypoints, status_name, solve_seconds, solve_checks


# ---------------------------------------------------------------------- planning


def _vectors(*arrays) -> list[np.ndarray]:
    """``arrays`` (start, goal, lower, upper) as flat float vectors of one length."""
    out = [np.asarray(a, dtype=float).reshape(-1) for a in arrays]
    if len({len(v) for v in out}) != 1:
        raise ValueError(f"start, goal, lower and upper must have one length, got {', '.join(str(len(v)) for v in out)}")
    return out


def _out_of_budget(status_name: str, time_used: bool, checks_used: bool) -> str:
    """``"checks"`` or ``"time"`` when a failed search ran out of that budget, else ``""``.
    Sampling planners run until the limit unless they succeed (OMPL then says TIMEOUT, or
    APPROXIMATE_SOLUTION when it kept the closest approach); batch planners such as FMT can
    give up sooner, having used their samples."""
    if status_name not in ("TIMEOUT", "APPROXIMATE_SOLUTION"):
        return ""
    return "checks" if checks_used else "time" if time_used else ""


def plan_motion(
    valid: Validity,
    start: Sequence[float] | np.ndarray,
    goal: Sequence[float] | np.ndarray,
    lower: Sequence[float] | np.ndarray,
    upper: Sequence[float] | np.ndarray,
    *,
    planner: str = "RRTConnect",
    time_limit: float = 1.0,
    resolution: float = 0.05,
    edge_step: float = EDGE_STEP,
    search_step: float = SEARCH_STEP,
    seed: int | None = None,
    simplify: bool = True,
    explain: Explain | None = None,
    valid_batch: BatchValidity | None = None,
    check_limit: int | None = None,
) -> MotionResult:
    """Plan a collision-free joint-space path from ``start`` to ``goal``.

    ``valid(q)`` decides a single configuration; ``valid_batch(Q)`` (optional) decides
    the rows of a K x dof array in one call and is used for every edge check when given;
    ``explain(q)`` (optional) names what a rejected start or goal touches. ``planner``
    is the name of an ``ompl.geometric`` planner (see :func:`available_planners`; an
    unknown name raises :class:`tamp.TampError`). ``resolution`` (rad) is the largest
    joint step between returned waypoints; ``edge_step`` (rad) the largest joint step
    between the checked states of the returned path's edges; ``search_step`` (rad) that
    of the sampling planner's own checks (see :data:`SEARCH_STEP`). ``seed`` makes the sampling reproducible (see the module
    docstring for which planners honour it fully). ``check_limit``: the sampling planner's
    budget in checked states, shared by its (at most two) attempts, for
    :data:`COUNTED_PLANNERS` (ignored by the others); ``time_limit`` (s) is the wall-clock
    cap either way. With a seed and a check limit that binds first, the answer does not
    depend on the machine's speed or load.
    """
    t0 = time.perf_counter()
    start_q, goal_q, lo, hi = _vectors(start, goal, lower, upper)
    if min(resolution, edge_step, search_step) <= 0:
        raise ValueError(f"resolution, edge_step and search_step must be positive, got {resolution}, {edge_step}, {search_step}")
    _planner_class(planner)  # an unknown name is an error even when no planner runs

    def result(path: np.ndarray | None, status: str, reason: str, straight: bool = False) -> MotionResult:
        return MotionResult(path, status, reason, planner, time.perf_counter() - t0, path_length(path), straight)

    if not (_in_limits(start_q, lo, hi) and valid(start_q)):
        return result(None, "start-invalid", _describe("start", start_q, lo, hi, explain))
    if not (_in_limits(goal_q, lo, hi) and valid(goal_q)):
        return result(None, "goal-invalid", _describe("goal", goal_q, lo, hi, explain))

    # The returned waypoints are what a consumer interpolates, so the final check is of
    # their edges, ``densify(path, edge_step)``, whatever the planner checked before.
    line = interpolate(np.stack([start_q, goal_q]), resolution)
    if _states_valid(densify(line, edge_step)[1:-1], valid, valid_batch):
        return result(line, "solved", "straight line is free", straight=True)

    query = _Query(valid, valid_batch, start_q, goal_q, lo, hi, planner, seed, simplify, resolution, edge_step)
    return result(*_sampled(query, t0, time_limit, search_step, check_limit))


@dataclass(frozen=True)
class _Query:
    """What every sampling attempt of one :func:`plan_motion` call shares."""

    valid: Validity
    valid_batch: BatchValidity | None
    start: np.ndarray
    goal: np.ndarray
    lower: np.ndarray
    upper: np.ndarray
    planner: str
    seed: int | None
    simplify: bool
    resolution: float
    edge_step: float


def _sampled(q: _Query, t0: float, time_limit: float, search_step: float,
             check_limit: int | None) -> tuple[np.ndarray | None, str, str]:  # fmt: skip
    """(path, status, reason) of a sampling planner, searching and simplifying with edges
    checked at search_step. If its path fails the final check, it plans again with every
    check at edge_step; failing then means `valid` is not a pure function (or a state
    rounded across a surface)."""
    planner = q.planner
    counted = check_limit is not None and planner in COUNTED_PLANNERS
    checks_left = int(check_limit) if counted else None
    no_path_in_time = f"no path within {float(time_limit)} s ({planner})"
    no_path_in_checks = f"no path within {checks_left} checked states ({planner})"
    for step in (max(search_step, q.edge_step), q.edge_step):
        remaining = time_limit - (time.perf_counter() - t0)
        if remaining <= 0 or (checks_left is not None and checks_left <= 0):
            return None, "timeout", no_path_in_time if remaining <= 0 else no_path_in_checks
        try:
            waypoints, status_name, solve_seconds, solve_checks = _ompl_solve(
                q.valid, q.start, q.goal, q.lower, q.upper, planner, remaining, step, q.seed, q.simplify,
                q.valid_batch, checks_left,
            )  # fmt: skip
        except BaseException as exc:
            # The traceback's frames hold the OMPL objects; free them now, not at exit.
            traceback.clear_frames(exc.__traceback__)
            raise
        if waypoints is None:
            out_of = _out_of_budget(status_name, solve_seconds >= 0.95 * remaining,
                                    checks_left is not None and solve_checks >= checks_left)  # fmt: skip
            if out_of:
                return None, "timeout", no_path_in_checks if out_of == "checks" else no_path_in_time
            detail = status_name.lower().replace("_", " ")
            return None, "no-path", f"{planner} found no path after {solve_seconds:.2f} s ({detail})"
        # OMPL's path ends at the goal up to rounding: pin the ends exactly.
        waypoints[0], waypoints[-1] = q.start, q.goal
        path = interpolate(waypoints, q.resolution)
        # One batch, not coarse states first: the search checked every edge at search_step,
        # so this check rarely fails and a second call would only add its fixed cost.
        if _all_valid(densify(path, q.edge_step)[1:-1], q.valid, q.valid_batch).all():
            return path, "solved", f"{planner} path with {len(waypoints)} vertices"
        if checks_left is not None:
            checks_left -= solve_checks
    return None, "no-path", f"{planner}'s path failed the final check of its edges (is `valid` deterministic?)"


# ---------------------------------------------------------------------- Cartesian


def _pose_error(target: np.ndarray, current: np.ndarray) -> np.ndarray:
    """6-vector (position; rotation) from ``current`` to ``target``, in the world frame."""
    return np.concatenate([target[:3, 3] - current[:3, 3], _rotation_log(target[:3, :3] @ current[:3, :3].T)])


def _rotation_log(r: np.ndarray) -> np.ndarray:
    """The log of one 3x3 rotation (see :func:`tamp.geometry.transforms.rotation_log`)."""
    return rotation_log(r[None])[0]


def _dls_ik(
    robot: Any,
    q: np.ndarray,
    target: np.ndarray,
    lower: np.ndarray,
    upper: np.ndarray,
    *,
    iterations: int = 30,
    damping: float = 0.02,
) -> tuple[np.ndarray, float, float]:
    """Damped least squares from ``q`` towards ``target``; returns (q, position error,
    angle error). Used with a nearby seed, it follows the line without jumping to
    another IK branch, which a global IK solver might."""
    for _ in range(iterations):
        err = _pose_error(target, robot.tcp(q))
        pos_err, ang_err = float(np.linalg.norm(err[:3])), float(np.linalg.norm(err[3:]))
        if pos_err < 1e-4 and ang_err < 1e-3:
            break
        jac = np.asarray(robot.jacobian(q), dtype=float)
        dq = dls_delta(jac[None], err[None], damping)[0]
        q = np.clip(q + dq, lower, upper)
    err = _pose_error(target, robot.tcp(q))
    return q, float(np.linalg.norm(err[:3])), float(np.linalg.norm(err[3:]))


def cartesian_path(
    robot: Any,
    start_q: Sequence[float] | np.ndarray,
    target_tcp: np.ndarray,
    valid: Validity,
    *,
    step: float = 0.01,
    max_joint_step: float = 0.05,
    explain: Explain | None = None,
    valid_batch: BatchValidity | None = None,
    edge_step: float = EDGE_STEP,
) -> MotionResult:
    """Move the tcp along the straight line from its pose at ``start_q`` to ``target_tcp``.

    The tcp position moves linearly and its orientation along the geodesic, in steps of
    at most ``step`` m (and 0.05 rad); each step is solved by damped least squares from
    the previous configuration using ``robot.jacobian`` (6 x dof, linear over angular
    velocity, world frame) and ``robot.tcp``. A step whose joints would move more than
    ``max_joint_step`` is halved (down to 1/16), so the returned waypoints honour it.
    Every waypoint is checked for validity, for its tcp staying within 5 mm (and 0.05
    rad) of the line, and for joint limits; then every edge between waypoints at most
    ``edge_step`` rad apart per joint (with ``valid_batch`` when given), so the joint
    motion a controller follows between waypoints is free too. ``robot`` needs
    ``lower``, ``upper``, ``tcp(q) -> 4x4`` and ``jacobian(q)``.
    """
    t0 = time.perf_counter()
    name = "cartesian"
    q = np.asarray(start_q, dtype=float).reshape(-1).copy()
    lower = np.asarray(robot.lower, dtype=float)
    upper = np.asarray(robot.upper, dtype=float)
    target = np.asarray(target_tcp, dtype=float)

    def result(path: np.ndarray | None, status: str, reason: str) -> MotionResult:
        return MotionResult(path, status, reason, name, time.perf_counter() - t0, path_length(path), False)

    def where(s: float) -> str:
        return f"{100 * s:.0f}%"

    if not (_in_limits(q, lower, upper) and valid(q)):
        return result(None, "start-invalid", _describe("start", q, lower, upper, explain))

    line = _Line.between(np.asarray(robot.tcp(q), dtype=float), target)
    distance, pose_at = line.distance, line.pose_at
    n = max(1, math.ceil(max(distance / step, float(np.linalg.norm(line.rot)) / 0.05) - 1e-9))
    path = [q.copy()]
    s, ds = 0.0, 1.0 / n
    while s < 1.0 - 1e-12:
        s_next = min(1.0, s + ds)
        q_next, pos_err, ang_err = _dls_ik(robot, q, pose_at(s_next), lower, upper)
        jump = float(np.max(np.abs(q_next - q)))
        if pos_err > 1e-3 or ang_err > 1e-2 or jump > max_joint_step:
            if ds > 1.0 / (16 * n):  # a smaller step may stay on the branch
                ds /= 2
                continue
            if pos_err > 1e-3 or ang_err > 1e-2:
                error = f"tcp error {1000 * pos_err:.1f} mm, {ang_err:.3f} rad"
                return result(None, "ik-failed", f"IK diverged at {where(s_next)} of the Cartesian path ({error})")
            return result(None, "joint-jump", f"Cartesian path needs a joint jump of {jump:.3f} rad (> "
                          f"{max_joint_step:g}) at {where(s_next)}, near a singularity or joint limit")  # fmt: skip
        off, ang = line.deviation(np.asarray(robot.tcp(q_next), dtype=float), s_next)
        if off > CARTESIAN_POSITION_TOLERANCE or ang > CARTESIAN_ANGLE_TOLERANCE:
            where_off = f"tcp {1000 * off:.1f} mm, {ang:.3f} rad off"
            return result(None, "deviation", f"Cartesian path leaves the line at {where(s_next)}: {where_off}")
        if not valid(q_next):
            detail = explain(q_next) if explain is not None else None
            return result(None, "blocked", f"Cartesian path blocked at {where(s_next)}" + (f": {detail}" if detail else ""))
        path.append(q_next)
        q, s = q_next, s_next
        ds = min(1.0 / n, ds * 2)  # grow back after a hard stretch
    waypoints = np.array(path)
    clipped = _clipped_corner(waypoints, valid, valid_batch, edge_step, explain)
    if clipped is not None:
        return result(None, "blocked", clipped)
    return result(waypoints, "solved", f"Cartesian path of {distance * 100:.1f} cm in {len(path) - 1} steps")


@dataclass(frozen=True)
class _Line:
    """The tcp's straight line: position from ``p0`` to ``p1``, orientation from ``r0``
    along the geodesic ``rot`` (world frame)."""

    p0: np.ndarray
    p1: np.ndarray
    r0: np.ndarray
    rot: np.ndarray
    distance: float

    @staticmethod
    def between(begin: np.ndarray, target: np.ndarray) -> "_Line":
        p0, p1, r0 = begin[:3, 3], target[:3, 3], begin[:3, :3]
        return _Line(p0, p1, r0, _rotation_log(target[:3, :3] @ r0.T), float(np.linalg.norm(p1 - p0)))

    def pose_at(self, s: float) -> np.ndarray:
        t = np.eye(4)
        t[:3, :3] = rotation_exp(s * self.rot) @ self.r0
        t[:3, 3] = self.p0 + s * (self.p1 - self.p0)
        return t

    def deviation(self, tk: np.ndarray, s: float) -> tuple[float, float]:
        """Distance of the tcp pose ``tk`` from the segment p0-p1, and angle from the pose at s."""
        p0, p1, p = self.p0, self.p1, tk[:3, 3]
        u = float(np.clip(np.dot(p - p0, p1 - p0) / max(self.distance**2, 1e-18), 0.0, 1.0))
        off = float(np.linalg.norm(p - (p0 + u * (p1 - p0))))
        ang = float(np.linalg.norm(_rotation_log(self.pose_at(s)[:3, :3] @ tk[:3, :3].T)))
        return off, ang


def _clipped_corner(waypoints: np.ndarray, valid: Validity, valid_batch: BatchValidity | None, edge_step: float,
                    explain: Explain | None) -> str | None:  # fmt: skip
    """Why the path is blocked between two free waypoints (a corner clipped: they are up to
    max_joint_step apart), or None when every edge is free."""
    bad = first_invalid_edge(waypoints, valid, valid_batch, edge_step)
    if bad is None:
        return None
    states = densify(waypoints[bad : bad + 2], edge_step)
    q_bad = states[~_all_valid(states, valid, valid_batch)][0]
    detail = explain(q_bad) if explain is not None else None
    at = f"{100 * (bad + 1) / (len(waypoints) - 1):.0f}%"
    return f"Cartesian path blocked between waypoints near {at}" + (f": {detail}" if detail else "")
