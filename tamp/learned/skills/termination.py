"""f_T learned: the skill's termination classifier decides when the skill has ended.

The classifier (:meth:`~tamp.learned.skills.model.SkillModel.ended`, trained with BCE on the
last ticks of each recorded skill, :mod:`tamp.learned.skills.train`) answers "has the skill
ended?", so it decides the end of the skill's *last* motion segment. The hand-written f_T
(:class:`~tamp.execute.policies.SegmentTermination`) still decides every earlier segment,
the grasp and release phases, and the failures (an object fallen out of the hand, a
timeout): a classifier that never fires ends in the hand-written timeout, not in a hang (held at the waypoint past the hand-written end, it times out after the same bound).

Per skill run, ``details`` (merged into :attr:`SkillRun.details`) says how many ticks the
classifier was asked (``learned_ft_ticks``), whether it ended the skill
(``learned_ft_ended``), whether it did so while the hand-written f_T still said RUNNING
and the arm was farther than the hand-written tolerance from the segment's last waypoint
(``learned_ft_early``, a false-early termination, with that largest joint error,
``learned_ft_early_error`` rad), and the ticks it kept
the skill running after the hand-written f_T had ended it (``learned_ft_late_ticks``).
"""

from __future__ import annotations

from typing import TYPE_CHECKING

import numpy as np

from tamp.execute.interfaces import Termination, TerminationCondition, Tick
from tamp.execute.policies import SegmentTermination
from tamp.learned.skills.model import SkillModel
from tamp.learned.skills.observation import observation

if TYPE_CHECKING:
    from tamp.execute.physics import PhysicsWorld
    from tamp.plan import Step

THRESHOLD = 0.5
PHASES = ("grasp", "release")  # contact-decided: always the hand-written f_T's


class LearnedTermination(TerminationCondition):
    """f_T of one skill from its trained classifier (``model``, ``k`` argument slots), with
    ``inner`` (default the hand-written f_T) for everything but the last segment's end."""

    name = "learned"

    def __init__(self, model: SkillModel, k: int, inner: SegmentTermination | None = None,
                 threshold: float = THRESHOLD) -> None:  # fmt: skip
        self.model, self.k, self.threshold = model, k, threshold
        self.inner = inner if inner is not None else SegmentTermination()
        self.last_segment = -1
        self.args: list[str] = []
        self.last_q: np.ndarray | None = None
        self.details: dict = {}
        self._reason = ""

    @property
    def reason(self) -> str:
        return self._reason or self.inner.reason

    @reason.setter
    def reason(self, text: str) -> None:
        self._reason = text

    def begin(self, step: "Step", motion: dict) -> None:
        self.inner.begin(step, motion)
        self.last_segment = len(motion.get("segments", [])) - 1
        self.args, self.last_q, self._reason = list(step.args), None, ""
        self.details = {"learned_ft_ticks": 0, "learned_ft_ended": 0, "learned_ft_early": 0,
                        "learned_ft_early_error": 0.0, "learned_ft_late_ticks": 0}  # fmt: skip

    def check(self, world: "PhysicsWorld", tick: Tick) -> Termination:
        hand = self.inner.check(world, tick)
        last = tick.segment_index == self.last_segment and tick.segment["kind"] not in PHASES
        if not last or hand in (Termination.TIMEOUT, Termination.FAILED):
            return hand
        q_before = np.asarray(world.q()) if self.last_q is None else self.last_q
        x, self.last_q = observation(world, [a for a in self.args if a in world.bodies], self.k, q_before)
        d = self.details
        d["learned_ft_ticks"] += 1
        if float(self.model.ended(x[None])[0]) >= self.threshold:
            d["learned_ft_ended"] = 1
            error = float(np.abs(self.last_q - tick.segment["waypoints"][-1]).max())
            if hand == Termination.RUNNING and error > self.inner.tolerance:  # not merely a tick before the hand's end
                d["learned_ft_early"] = 1  # ended away from the end: the arm was still on its way
                d["learned_ft_early_error"] = error
            return Termination.REACHED
        if hand != Termination.RUNNING:
            d["learned_ft_late_ticks"] += 1
        # the hand-written timeout is only reached while it says RUNNING; held past REACHED, the same bound applies
        if self.inner.overdue(tick):
            self.reason = f"the learned f_T did not end the {tick.segment['kind']} within {tick.elapsed:.2f} s"
            return Termination.TIMEOUT
        return Termination.RUNNING


__all__ = ["LearnedTermination", "THRESHOLD"]
