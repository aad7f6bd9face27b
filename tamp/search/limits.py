"""Time and node limits shared by the searches."""

from __future__ import annotations

from tamp.deadline import Deadline
from tamp.search.result import NODE_LIMIT, SOLVED, TIME_LIMIT, UNREACHABLE, SearchResult, SearchStats


class Limits:
    """Checks a search's budget; ``exceeded`` returns the failing result or None."""

    def __init__(self, time_limit: Deadline | float | None = None, node_limit: int | None = None) -> None:
        """``time_limit``: seconds from now, or the planning call's :class:`Deadline` (so the
        clock includes grounding and leaves geometric verification what the search did not use)."""
        self.deadline = Deadline.of(time_limit)
        self.node_limit = node_limit

    def elapsed(self) -> float:
        return self.deadline.elapsed()

    def exceeded(self, stats: SearchStats) -> SearchResult | None:
        if self.node_limit is not None and stats.expanded >= self.node_limit:
            return self.fail(stats, NODE_LIMIT, f"node limit of {self.node_limit} expansions reached")
        if self.deadline.expired():
            return self.fail(stats, TIME_LIMIT, f"{self.deadline.describe()} reached")
        return None

    def fail(self, stats: SearchStats, status: str, reason: str) -> SearchResult:
        stats.seconds = self.elapsed()
        if status != UNREACHABLE:
            reason = f"{reason} after {stats.expanded} states expanded"
        return SearchResult(status, None, stats, reason)

    def done(self, stats: SearchStats, ops: list[int]) -> SearchResult:
        stats.seconds = self.elapsed()
        return SearchResult(SOLVED, ops, stats)
