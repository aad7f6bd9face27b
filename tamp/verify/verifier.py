"""Geometric verification of a symbolic plan: parameters and motions for every step.

Depth-first search over parameter samples with backtracking: when no sample of step k
works, the search returns to step k-1 and tries its next sample, so a later step can
force an earlier choice (a grasp, a placement) to change. Seeded, budgeted.
"""

from __future__ import annotations

import time
from collections import Counter
from dataclasses import dataclass, field

from tamp.verify.skills import SKILLS, Segment, StepOutcome
from tamp.errors import TampError
from tamp.geometry.scene import Scene
from tamp.plan import Step
from tamp.verify.context import BudgetExceeded, GeometryContext


@dataclass
class VerifiedStep:
    """One verified step: its parameters, motions and the scene before and after it."""

    step: Step
    params: dict
    segments: list[Segment]
    scene_before: Scene
    scene_after: Scene


@dataclass
class Verification:
    """The outcome: all steps verified, or the step that failed, its skill and the reason.

    ``exhausted``: the time budget ran out, so the failure says nothing about the plan."""

    ok: bool
    steps: list[VerifiedStep] = field(default_factory=list)
    failed_step: int | None = None  # 0-based index into the plan
    skill: str | None = None
    reason: str = ""
    seconds: float = 0.0
    samples: int = 0
    exhausted: bool = False

    def message(self) -> str:
        if self.ok:
            return "geometrically feasible"
        return f"step {self.failed_step + 1} ({self.skill}): {self.reason}"


def implementation(skill: str):
    """The registered implementation of a skill, instantiated."""
    if skill not in SKILLS:
        raise TampError(f"skill {skill} has no geometric implementation (known: {', '.join(SKILLS.names())}); "
                        f"register one with @register_skill({skill!r}) (tamp.verify.skills) in a file named by "
                        f"TAMP_PLUGINS")  # fmt: skip
    return SKILLS.get(skill)()


PrefixCache = dict[tuple[Step, ...], list[VerifiedStep]]


class _SampleBudget(Exception):
    """This plan used up its samples; the most common failure so far is the verdict."""


class _Independent(Exception):
    """Every sample of step ``step`` failed whatever the earlier steps chose: backtracking
    into them is wasted, the plan fails there."""

    def __init__(self, step: int) -> None:
        super().__init__(step)
        self.step = step


def verify(ctx: GeometryContext, scene: Scene, steps: list[Step], cache: PrefixCache | None = None) -> Verification:
    """Find parameters and motions for ``steps`` from ``scene``, backtracking over samples.

    With a ``cache`` of verified prefixes (shared across the plans of one planning run),
    the search first continues from the longest verified prefix of ``steps``; only if that
    fails does it search the whole plan again. Verified prefixes are added to the cache.
    """
    start = time.perf_counter()
    impls = [implementation(s.skill) for s in steps]
    reasons: list[Counter] = [Counter() for _ in steps]
    deepest = [0]
    used = [0]  # samples spent on this plan
    cache = {} if cache is None else cache

    def search(i: int, current: Scene, chain: list[VerifiedStep]) -> list[VerifiedStep] | None:
        if chain:
            cache.setdefault(tuple(steps[:i]), list(chain))  # a verified prefix, kept for later plans
        if i == len(steps):
            return []
        deepest[0] = max(deepest[0], i)
        independent = None  # every failure so far at step i independent of earlier choices
        for params in impls[i].sample(ctx, current, steps[i].args):
            ctx.check_budget()
            ctx.stats.samples += 1
            used[0] += 1
            if used[0] > ctx.options.samples_per_plan:
                raise _SampleBudget()
            outcome: StepOutcome = impls[i].check(ctx, current, steps[i].args, params)
            if not outcome.ok:
                reasons[i][outcome.reason] += 1
                independent = outcome.independent and independent is not False
                continue
            independent = False
            done = VerifiedStep(steps[i], outcome.params, outcome.segments, current, outcome.scene)
            rest = search(i + 1, outcome.scene, [*chain, done])
            if rest is not None:
                return [done, *rest]
        if independent is None and impls[i].unsampleable(ctx, current, steps[i].args):
            independent = True  # no sample at all, and there never will be
        if not reasons[i]:
            reasons[i]["no parameter sample for this step"] += 1
        if independent:
            raise _Independent(i)
        return None

    def from_cache() -> list[VerifiedStep] | None:
        # The whole plan first: a plan verified before (a search node's chain) is that chain,
        # not a fresh sample of its last step, which can fail where the first one held (a
        # text2motion plan the search had verified came back geometry-failed from the final check).
        for k in range(len(steps), 0, -1):
            prefix = cache.get(tuple(steps[:k]))
            if prefix is not None:
                rest = search(k, prefix[-1].scene_after, prefix)
                return None if rest is None else [*prefix, *rest]
        return None

    budget_reason = ""  # set when the time budget ran out
    try:
        found = from_cache() or search(0, scene, [])
    except BudgetExceeded as exc:
        found, budget_reason = None, str(exc)
    except _SampleBudget:
        found = None
    except _Independent as exc:
        found, deepest[0] = None, exc.step
    seconds = time.perf_counter() - start
    if found is not None:
        return Verification(True, found, seconds=seconds, samples=ctx.stats.samples)
    k = deepest[0]
    reason = budget_reason or (reasons[k].most_common(1)[0][0] if reasons[k] else "no feasible parameters")
    return Verification(False, [], k, str(steps[k]), reason, seconds, ctx.stats.samples, exhausted=bool(budget_reason))
