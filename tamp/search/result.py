"""What every search returns: a status, the operator sequence and statistics."""

from __future__ import annotations

from dataclasses import dataclass, field

from tamp.plan import PlanStatus
from tamp.stats import SearchStats  # defined with the other plan statistics; imported from here too

SOLVED = PlanStatus.SOLVED
UNREACHABLE = PlanStatus.UNREACHABLE
EXHAUSTED = PlanStatus.EXHAUSTED
TIME_LIMIT = PlanStatus.TIME_LIMIT
NODE_LIMIT = PlanStatus.NODE_LIMIT


@dataclass
class SearchResult:
    status: PlanStatus
    ops: list[int] | None = None
    stats: SearchStats = field(default_factory=SearchStats)
    reason: str = ""

    @property
    def solved(self) -> bool:
        return self.status == SOLVED
