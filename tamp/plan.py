"""Plans: symbolic steps plus search statistics, and the IPC plan-file format."""

from __future__ import annotations

import re
from dataclasses import dataclass, field
from enum import StrEnum
from typing import Iterator

from tamp.errors import SourcePos, TampError
from tamp.stats import PlanStats


@dataclass(frozen=True)
class Step:
    """One ground skill application, e.g. ``(pick-up a)``."""

    skill: str
    args: tuple[str, ...] = ()
    pos: SourcePos | None = field(default=None, compare=False, repr=False)

    def __str__(self) -> str:
        return "(" + " ".join((self.skill, *self.args)) + ")"


class PlanStatus(StrEnum):
    """How a planning call ended. A ``str``, so ``plan.status == "solved"`` and JSON keep working."""

    SOLVED = "solved"
    UNREACHABLE = "unreachable"  # the goal is unreachable even in the delete relaxation
    EXHAUSTED = "exhausted"  # every reachable state was expanded
    TIME_LIMIT = "time-limit"
    NODE_LIMIT = "node-limit"
    GEOMETRY_FAILED = "geometry-failed"  # no candidate plan passed geometric verification
    GOAL_NOT_REACHED = "goal-not-reached"  # an LLM planner's plan misses the formal goal
    FAILED = "failed"


@dataclass
class Plan:
    """The result of :func:`tamp.plan`: the steps (when solved), status and statistics."""

    steps: list[Step]
    planner: str
    solved: bool
    status: PlanStatus | str
    reason: str = ""
    stats: PlanStats = field(default_factory=PlanStats)
    geometry: dict | None = None  # for geometric problems: everything needed to replay the plan

    def __post_init__(self) -> None:
        # A plugin planner may report its statistics as a plain dict and its status as a
        # string: typed here, once (a status of its own stays a string).
        self.stats = PlanStats.from_mapping(self.stats)
        if self.status in PlanStatus._value2member_map_:
            self.status = PlanStatus(self.status)

    def __len__(self) -> int:
        return len(self.steps)

    def __iter__(self) -> Iterator[Step]:
        return iter(self.steps)

    def __bool__(self) -> bool:
        return self.solved

    def to_ipc(self) -> str:
        """One ``(skill arg ...)`` per line, as IPC planners and VAL expect."""
        return "".join(f"{step}\n" for step in self.steps)

    def to_dict(self) -> dict:
        return {
            "solved": self.solved,
            "status": self.status,
            "planner": self.planner,
            "plan": [str(s) for s in self.steps],
            "length": len(self.steps),
            "reason": self.reason,
            "stats": self.stats.to_dict(),
            **({"geometry": self.geometry} if self.geometry is not None else {}),
        }


_STEP = re.compile(r"\(([^()]*)\)")


def parse_plan(text: str, file: str | None = None) -> list[Step]:
    """Parse an IPC plan: ``(skill a b)`` per line; ``;`` comments and ``0: (...) [1]`` forms allowed."""
    steps = []
    for number, line in enumerate(text.split("\n"), 1):  # line numbers as TampError counts them
        code = line.split(";", 1)[0].strip()
        if not code:
            continue
        match = _STEP.search(code)
        rest = code[match.end() :].strip() if match else code
        if match is None or (rest and not re.fullmatch(r"\[[0-9.]+\]", rest)):
            raise TampError("expected a step such as (skill arg ...)", SourcePos(file, number, 1), source=text)
        words = match.group(1).lower().split()
        if not words:
            raise TampError("empty step ()", SourcePos(file, number, match.start() + 1), source=text)
        steps.append(Step(words[0], tuple(words[1:]), SourcePos(file, number, match.start() + 1)))
    return steps
