"""Task and motion planning: symbolic candidates, geometric verification, the first feasible plan.

Candidates come from the plan enumerator in breadth-first (nondecreasing length) order,
after the symbolic planner's own plan; the first that the one verdict accepts
(:func:`tamp.verify.verdict.check`: verified geometry, and the goal in the classifiers'
state of its final scene) is the plan. Loops are allowed: a skill whose effect is purely
geometric (pulling a box into reach) leaves the symbolic state as it was. A plan whose verification
fails at step k proves its prefix of k+1 steps infeasible (within the sampling budget),
so every later candidate with that prefix is skipped without a look.
"""

from __future__ import annotations

import itertools
from dataclasses import replace
import time
from typing import Iterable

from tamp.deadline import Deadline
from tamp.model import Problem
from tamp.plan import Plan, PlanStatus, Step
from tamp.search.steps import enumerate_plans
from tamp.progress import tick
from tamp.stats import StepFailure, VerificationStats
from tamp.verify.context import GeometryContext, VerifyOptions
from tamp.verify.replay import replay_data
from tamp.verify.verdict import Judgement, check
from tamp.verify.verifier import PrefixCache, Verification, verify


def plan_with_geometry(
    problem: Problem,
    symbolic: Plan,
    *,
    seed: int | None = 0,
    time_limit: Deadline | float = 30.0,
    max_candidates: int | None = None,
    max_length: int | None = None,
    options: VerifyOptions | None = None,
) -> Plan:
    """The shortest (in enumeration order) symbolic plan that passes geometric verification.

    ``time_limit``: seconds, or the planning call's deadline (what the search left of it);
    candidate enumeration and every verification share it."""
    start = time.perf_counter()
    deadline = Deadline.of(time_limit)
    scene = problem.initial_scene
    ctx = GeometryContext(scene, options or VerifyOptions(), seed, deadline)
    if not symbolic.solved:
        return _with_geometry_stats(symbolic, ctx, 0, start, None)
    cache: PrefixCache = {}
    dead: set[tuple[Step, ...]] = set()
    tried = missed = 0
    last: Verification | None = None
    limit = max_length if max_length is not None else len(symbolic) + 6
    candidates: Iterable[list[Step]] = itertools.chain(
        [symbolic.steps], enumerate_plans(problem, max_length=limit, allow_loops=True, time_limit=deadline)
    )
    seen: set[tuple[Step, ...]] = set()
    for steps in candidates:
        key = tuple(steps)
        if key in seen or any(key[:k] in dead for k in range(1, len(key) + 1)):
            continue
        seen.add(key)
        if deadline.expired() or (max_candidates is not None and tried >= max_candidates):
            break
        tried += 1
        tick(f"verifying candidate {tried} ({len(steps)} steps)")
        last = verify(ctx, scene, steps, cache)
        if last.ok:
            plan = Plan(list(steps), symbolic.planner, True, PlanStatus.SOLVED, "", replace(symbolic.stats))
            plan.geometry = replay_data(ctx, last)
            judgement = check(problem, plan)
            if judgement.success:
                return _with_geometry_stats(plan, ctx, tried, start, last)
            missed += 1  # the motion did not bring about what the effects claim: try the next candidate
            continue
        if last.exhausted:  # out of time: the failure proves nothing about the prefix
            break
        dead.add(key[: last.failed_step + 1])
    reason = "no symbolic plan passed geometric verification"
    if missed:
        reason += f" ({missed} verified, but the goal did not hold in the final scene)"
    if last is not None and not last.ok:
        reason += f" ({tried} tried; the last failed at {last.message()})"
    if deadline.expired():
        reason += f"; {deadline.describe()} reached"
    failed = Plan([], symbolic.planner, False, PlanStatus.GEOMETRY_FAILED, reason, replace(symbolic.stats))
    return _with_geometry_stats(failed, ctx, tried, start, last)


def _with_geometry_stats(plan: Plan, ctx: GeometryContext, tried: int, start: float, last: Verification | None) -> Plan:
    plan.stats.geometry = geometry_stats(ctx, tried, time.perf_counter() - start, last)
    return plan


def geometry_stats(ctx: GeometryContext, tried: int, seconds: float, last: Verification | None) -> VerificationStats:
    """The plan's verification statistics from ``ctx``'s counters (``last``: the last verification)."""
    counts = ctx.stats
    failure = None
    if last is not None and not last.ok:
        failure = StepFailure((last.failed_step or 0) + 1, last.skill, last.reason)
    return VerificationStats(tried, round(seconds, 4), counts.samples, counts.ik_calls, counts.motion_plans,
                             counts.cartesian_paths, failure)  # fmt: skip


def verify_steps(problem: Problem, steps: list[Step], *, seed: int | None = 0,
                 time_limit: Deadline | float = 60.0) -> tuple[Plan, Judgement]:  # fmt: skip
    """These ``steps`` alone (no other candidate) verified from the initial scene, and the one
    verdict on them: ``tamp validate`` on a problem with a scene."""
    start = time.perf_counter()
    ctx = GeometryContext(problem.initial_scene, VerifyOptions(), seed, Deadline.of(time_limit))
    last = verify(ctx, problem.initial_scene, list(steps), {})
    at = (last.failed_step or 0) + 1
    reason = "" if last.ok else f"no geometry for these steps: step {at} {last.skill}: {last.reason}"
    plan = Plan(list(steps), "validate", last.ok, PlanStatus.SOLVED if last.ok else PlanStatus.GEOMETRY_FAILED, reason)
    if last.ok:
        plan.geometry = replay_data(ctx, last)
    judgement = check(problem, plan)  # the one verdict; without geometry it is UNVERIFIED, here with the failed step
    return _with_geometry_stats(plan, ctx, 1, start, last), replace(judgement, reason=reason or judgement.reason)
