"""What every search returns: a status, the operator sequence and statistics."""

from __future__ import annotations

from dataclasses import asdict, dataclass, field

SOLVED = "solved"
UNREACHABLE = "unreachable"  # the goal is unreachable even in the delete relaxation
EXHAUSTED = "exhausted"  # every reachable state was expanded
TIME_LIMIT = "time-limit"
NODE_LIMIT = "node-limit"


@dataclass
class SearchStats:
    expanded: int = 0
    generated: int = 0
    evaluated: int = 0
    seconds: float = 0.0
    peak_memory_bytes: int = 0

    @property
    def expanded_per_second(self) -> float:
        return self.expanded / self.seconds if self.seconds > 0 else 0.0

    def to_dict(self) -> dict:
        return {**asdict(self), "expanded_per_second": round(self.expanded_per_second, 1)}


@dataclass
class SearchResult:
    status: str
    ops: list[int] | None = None
    stats: SearchStats = field(default_factory=SearchStats)
    reason: str = ""

    @property
    def solved(self) -> bool:
        return self.status == SOLVED
