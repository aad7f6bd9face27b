"""Time and node limits shared by the searches."""

from __future__ import annotations

import time

from tamp.search.result import NODE_LIMIT, SOLVED, TIME_LIMIT, UNREACHABLE, SearchResult, SearchStats


class Limits:
    """Checks a search's budget; ``exceeded`` returns the failing result or None."""

    def __init__(self, time_limit: float | None = None, node_limit: int | None = None, start: float | None = None) -> None:
        """``start`` (a ``time.perf_counter()`` value) lets the clock include work done before the search."""
        self.start = time.perf_counter() if start is None else start
        self.time_limit = time_limit
        self.node_limit = node_limit

    def elapsed(self) -> float:
        return time.perf_counter() - self.start

    def exceeded(self, stats: SearchStats) -> SearchResult | None:
        if self.node_limit is not None and stats.expanded >= self.node_limit:
            return self.fail(stats, NODE_LIMIT, f"node limit of {self.node_limit} expansions reached")
        if self.time_limit is not None and self.elapsed() >= self.time_limit:
            return self.fail(stats, TIME_LIMIT, f"time limit of {self.time_limit:g} s reached")
        return None

    def fail(self, stats: SearchStats, status: str, reason: str) -> SearchResult:
        stats.seconds = self.elapsed()
        if status != UNREACHABLE:
            reason = f"{reason} after {stats.expanded} states expanded"
        return SearchResult(status, None, stats, reason)

    def done(self, stats: SearchStats, ops: list[int]) -> SearchResult:
        stats.seconds = self.elapsed()
        return SearchResult(SOLVED, ops, stats)
