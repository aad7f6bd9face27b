"""One time budget per planning call: a :class:`Deadline` made from ``time_limit`` and passed down.

``tamp.plan(problem, time_limit=T)`` starts one clock. Grounding, search, geometric
verification and an LLM planner's language-model calls all read that clock; a part that
wants less than the whole (one verification, one predicted goal set) takes a
:meth:`Deadline.child`, which can shorten the budget but never extend it past its parent.
"""

from __future__ import annotations

import math
import time
from dataclasses import dataclass


@dataclass(frozen=True)
class Deadline:
    """A point on the ``time.perf_counter()`` clock by which work must stop (``end=inf``: none).

    ``limit`` is the budget the caller asked for, kept for messages
    ("time limit of 2 s reached") even when the deadline is a child of a shorter one.
    """

    start: float
    end: float = math.inf
    limit: float | None = None

    @classmethod
    def after(cls, seconds: float | None, start: float | None = None) -> Deadline:
        """A deadline ``seconds`` after ``start`` (default now); ``None`` means unbounded."""
        now = time.perf_counter() if start is None else start
        if seconds is None:
            return cls(now)
        return cls(now, now + max(0.0, float(seconds)), float(seconds))

    @classmethod
    def of(cls, budget: Deadline | float | None, start: float | None = None) -> Deadline:
        """``budget`` itself when it is a deadline, else :meth:`after` it: planners accept either,
        so a caller that already holds a deadline passes it on instead of starting a clock."""
        return budget if isinstance(budget, Deadline) else cls.after(budget, start)

    @property
    def bounded(self) -> bool:
        return math.isfinite(self.end)

    def elapsed(self) -> float:
        return time.perf_counter() - self.start

    def remaining(self) -> float:
        """Seconds left (``inf`` when unbounded, never negative)."""
        return max(0.0, self.end - time.perf_counter()) if self.bounded else math.inf

    def expired(self) -> bool:
        return self.bounded and time.perf_counter() >= self.end

    def child(self, seconds: float | None = None, fraction: float | None = None) -> Deadline:
        """A sub-budget starting now: ``seconds``, or ``fraction`` of what remains, and never
        past this deadline (neither given: the same end). ``limit`` is the child's own budget."""
        now = time.perf_counter()
        end = self.end
        if fraction is not None and self.bounded:
            end = min(end, now + max(0.0, fraction) * self.remaining())
        if seconds is not None:
            end = min(end, now + max(0.0, float(seconds)))
        return Deadline(now, end, None if not math.isfinite(end) else round(end - now, 6))

    def cap(self, seconds: float) -> float:
        """``seconds``, or less when less remains (a per-query limit such as a motion planner's)."""
        return min(float(seconds), self.remaining())

    def describe(self) -> str:
        """``time limit of T s`` for messages."""
        limit = self.limit if self.limit is not None else (self.end - self.start if self.bounded else math.inf)
        return f"time limit of {limit:g} s"
