"""What a plan reports about the work behind it: typed statistics, one dataclass per part.

:class:`PlanStats` is ``Plan.stats``: search, grounding, geometric verification and LLM
statistics, each ``None`` when that part did not run. ``to_dict()`` gives the JSON form
(the search counters at the top level, then ``grounding``, ``geometry`` and ``llm``) that
``tamp plan --json`` writes. Every record is also a read-only mapping over that form, so
``plan.stats["geometry"]["samples"]`` reads as it did when the statistics were dicts.
"""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import asdict, dataclass, field, fields
from typing import Any, Iterator


class Record(Mapping):
    """Mapping access to a dataclass's :meth:`to_dict` form; a field holding a record is
    returned as that record, and a field that is ``None`` reads as absent. Subclasses are
    ``@dataclass(eq=True)``, so equality is field by field, not Mapping's dict comparison."""

    def to_dict(self) -> dict:
        return {f.name: _plain(getattr(self, f.name)) for f in fields(self) if getattr(self, f.name) is not None}

    def __getitem__(self, key: str) -> Any:
        if key in {f.name for f in fields(self)}:
            value = getattr(self, key)
            if value is None:
                raise KeyError(key)
            return value
        return self.to_dict()[key]

    def __iter__(self) -> Iterator[str]:
        return iter(self.to_dict())

    def __len__(self) -> int:
        return len(self.to_dict())


def _plain(value: Any) -> Any:
    if isinstance(value, Record):
        return value.to_dict()
    if isinstance(value, dict):
        return {k: _plain(v) for k, v in value.items()}
    if isinstance(value, list):
        return [_plain(v) for v in value]
    return value


@dataclass(eq=True)
class SearchStats(Record):
    """A symbolic search's counters."""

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


@dataclass(eq=True)
class GroundingStats(Record):
    facts: int = 0
    operators: int = 0
    seconds: float = 0.0


@dataclass(eq=True)
class StepFailure(Record):
    """Where the last failed verification stopped (``step`` is 1-based)."""

    step: int
    skill: str | None
    reason: str


@dataclass(eq=True)
class VerificationStats(Record):
    """Geometric verification of a planning run: candidates, samples, IK and motion queries."""

    candidates_verified: int = 0
    seconds: float = 0.0
    samples: int = 0
    ik_calls: int = 0
    motion_plans: int = 0
    cartesian_paths: int = 0
    last_failure: StepFailure | None = None


@dataclass(eq=True)
class LLMUsage(Record):
    """An LLM planner's language-model use: calls, tokens, time and every rejected proposal.

    ``details`` holds what one planner reports and the others do not (SayCan's trace, the
    hierarchical planner's candidates, LLM+P's predicted goals); it is merged into the dict form.
    """

    backend: str = ""
    model: str | None = None
    adapter: str | None = None
    adapter_kind: str | None = None  # domain | general | given | none (tamp.llm.adapters.adapter_kind)
    prompt: str | None = None  # zero-shot, or the few-shot examples' count and file
    load_seconds: float = 0.0
    calls: int = 0
    score_calls: int = 0
    generate_calls: int = 0
    prompt_tokens: int = 0
    completion_tokens: int = 0
    seconds: float = 0.0
    seconds_total: float = 0.0
    rejected: int = 0
    rejected_by_kind: dict[str, int] = field(default_factory=dict)
    score_methods: dict[str, int] = field(default_factory=dict)
    rejections: list[dict] = field(default_factory=list)
    errors: list[str] = field(default_factory=list)
    details: dict[str, Any] = field(default_factory=dict)

    @property
    def tokens(self) -> int:
        return self.prompt_tokens + self.completion_tokens

    def to_dict(self) -> dict:
        out = {f.name: _plain(getattr(self, f.name)) for f in fields(self) if f.name != "details"}
        return {**out, **_plain(self.details)}


@dataclass(eq=True)
class PlanStats(Record):
    """``Plan.stats``: each part's statistics, ``None`` where that part did not run; ``extra``:
    a plugin planner's own statistics, written next to the others."""

    search: SearchStats | None = None
    grounding: GroundingStats | None = None
    geometry: VerificationStats | None = None
    llm: LLMUsage | None = None
    extra: dict[str, Any] = field(default_factory=dict)

    @classmethod
    def from_mapping(cls, data: Mapping[str, Any]) -> PlanStats:
        """Typed statistics from their dict form (as :meth:`to_dict` writes it, or a plugin
        planner's own dict): known parts become records, anything else stays in ``extra``."""
        if isinstance(data, PlanStats):
            return data
        data = dict(data)
        out = cls()
        names = [f.name for f in fields(SearchStats)]
        if all(n in data for n in names):  # the search counters as to_dict writes them; else kept as written
            out.search = SearchStats(**{n: data.pop(n) for n in names})
            data.pop("expanded_per_second", None)
        if isinstance(data.get("grounding"), Mapping):
            out.grounding = GroundingStats(**data.pop("grounding"))
        if isinstance(data.get("geometry"), Mapping):
            geometry = dict(data.pop("geometry"))
            failure = geometry.pop("last_failure", None)
            out.geometry = VerificationStats(**geometry, last_failure=StepFailure(**failure) if failure else None)
        if isinstance(data.get("llm"), Mapping):
            llm = dict(data.pop("llm"))
            known = {f.name for f in fields(LLMUsage)} - {"details"}
            out.llm = LLMUsage(**{k: llm.pop(k) for k in list(llm) if k in known}, details=llm)
        out.extra = data
        return out

    def to_dict(self) -> dict:
        out = self.search.to_dict() if self.search is not None else {}
        out.update(_plain(self.extra))
        for name in ("grounding", "geometry", "llm"):
            value = getattr(self, name)
            if value is not None:
                out[name] = value.to_dict()
        return out

    def __getitem__(self, key: str) -> Any:
        if key in ("search", "extra"):  # not keys of the dict form: the search counters are top-level there
            raise KeyError(key)
        return super().__getitem__(key)
