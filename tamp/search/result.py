"""What every search returns: a status, the operator sequence and statistics."""

from __future__ import annotations

from dataclasses import dataclass, field

from tamp.stats import SearchStats  # defined with the other plan statistics; imported from here too

SOLVED = "solved"
UNREACHABLE = "unreachable"  # the goal is unreachable even in the delete relaxation
EXHAUSTED = "exhausted"  # every reachable state was expanded
TIME_LIMIT = "time-limit"
NODE_LIMIT = "node-limit"


@dataclass
class SearchResult:
    status: str
    ops: list[int] | None = None
    stats: SearchStats = field(default_factory=SearchStats)
    reason: str = ""

    @property
    def solved(self) -> bool:
        return self.status == SOLVED
