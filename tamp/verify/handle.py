"""One planning run's geometry: verification from the initial scene with a prefix cache,
a step at a time or a whole prefix, the counts and the last failure for ``plan.stats``.

The LLM planners hold one (:class:`tamp.llm.planners.common.Run`); every verification gets
:attr:`VerifyOptions.time_limit` at most and never more than the run has left.
"""

from __future__ import annotations

from tamp.deadline import Deadline
from tamp.errors import TampError
from tamp.plan import Step
from tamp.stats import VerificationStats
from tamp.verify.context import GeometryContext, VerifyOptions
from tamp.verify.verifier import PrefixCache, Verification, VerifiedStep, verify


class GeometryHandle:
    """The verification context, prefix cache and counts of one run over ``scene``."""

    def __init__(self, scene, seed: int | None, deadline: Deadline, options: VerifyOptions | None = None) -> None:
        options = options or VerifyOptions()
        self.scene = scene
        self.deadline = deadline
        self.ctx = GeometryContext(scene, options, seed, deadline.child(options.time_limit))
        self.cache: PrefixCache = {}
        self.verifications = 0
        self.last_failure: Verification | None = None

    def verify(self, steps: list[Step], scene=None, cache: PrefixCache | None = None) -> Verification:
        """Verification of ``steps`` from ``scene`` (default: the initial scene, with the
        run's prefix cache). A verifier error is a failed verification with its reason."""
        self.ctx.deadline = self.deadline.child(self.ctx.options.time_limit)
        self.verifications += 1
        if scene is None:
            scene, cache = self.scene, self.cache
        try:
            result = verify(self.ctx, scene, list(steps), cache)
        except Exception as exc:  # a proposal must not crash the planner; the reason is kept
            reason = str(exc) if isinstance(exc, TampError) else f"verifier error {type(exc).__name__}: {exc}"
            result = Verification(False, [], max(len(steps) - 1, 0), str(steps[-1]) if steps else None, reason)
        if not result.ok:
            self.last_failure = result
        return result

    def extend(self, steps: list[Step], scene, chain: list[VerifiedStep], step: Step,
               backtrack: bool) -> tuple[list[VerifiedStep] | None, str]:  # fmt: skip
        """(the verified chain of ``steps + [step]``, "") or (None, why not). ``backtrack=False``:
        the step alone from ``scene``, the end of ``chain`` (SayCan's greedy execution);
        ``True``: the whole prefix from the initial scene, continuing the cached chain and
        searching earlier grasps and placements again only when that fails. The chain is
        cached under the new prefix either way, so a final verification continues from it."""
        prefix = [*steps, step]
        if backtrack:
            v = self.verify(prefix)
            found = v.steps
        else:
            v = self.verify([step], scene=scene, cache=None)
            found = [*chain, *v.steps]
        if not v.ok:
            return None, v.message() if backtrack else f"{v.reason}"
        self.cache.setdefault(tuple(prefix), list(found))
        return found, ""

    def replay(self, verification: Verification) -> dict:
        """The plan JSON's ``geometry`` for a verified plan."""
        from tamp.verify.replay import replay_data

        return replay_data(self.ctx, verification)

    def stats(self, seconds: float, solved: bool, verification: Verification | None) -> VerificationStats:
        """``plan.stats.geometry``: the run's counts, and the failure (``verification`` when it
        failed, else the last one) of a plan not solved."""
        from tamp.verify.planner import geometry_stats

        last = verification if (verification is not None and not verification.ok) else self.last_failure
        return geometry_stats(self.ctx, self.verifications, seconds, None if solved else last)
