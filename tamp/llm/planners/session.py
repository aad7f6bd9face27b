"""A planning run's language model: the backend with its adapter, the few-shot examples,
what the adapter was trained for, and the accounting of every call.

:class:`LanguageSession` is made once per run (:class:`tamp.llm.planners.common.Run`); which
adapter it loads is decided in :mod:`tamp.llm.adapters`. :class:`LLMAccount` wraps the backend
and counts what the run used (``plan.stats.llm``).
"""

from __future__ import annotations

import time
from dataclasses import dataclass, field, replace

from tamp.errors import TampError
from tamp.llm.backends.base import Generation, LanguageModel, ScoreResult
from tamp.model import Problem
from tamp.progress import tick
from tamp.stats import LLMUsage
from tamp.llm.planners.parsing import Rejection

MAX_REJECTIONS = 200  # kept in stats (the count is exact)


def resolve_backend(backend: str | LanguageModel = "local", **options) -> LanguageModel:
    """A :class:`LanguageModel` instance, or one made by name with ``tamp.llm.backends.factory.make_backend``."""
    if isinstance(backend, LanguageModel):
        return backend
    if not isinstance(backend, str):
        raise TampError(f"backend must be a name or a LanguageModel, not {type(backend).__name__}")
    from tamp.llm.backends.factory import make_backend

    return make_backend(backend, **options)


@dataclass
class LLMAccount:
    """Wraps a backend: counts what this planning run used (``used``) and keeps the rejections."""

    model: LanguageModel
    used: LLMUsage = field(default_factory=LLMUsage)
    adapter_kind: str | None = None
    prompt: str | None = None

    def score(self, prompt: str, options: list[str]) -> ScoreResult | None:
        return self.score_many([(prompt, options)])[0]

    def score_many(self, requests: list[tuple[str, list[str]]]) -> list[ScoreResult | None]:
        """:meth:`score` for several requests at once (one pass on the local backend); each
        request counts as a call."""
        used = self.used
        start = time.perf_counter()
        used.calls += len(requests)
        used.score_calls += len(requests)
        if len(requests) == 1:
            tick(f"LLM call {used.calls} (scoring {len(requests[0][1])} options)")
        else:
            tick(f"LLM calls {used.calls - len(requests) + 1}-{used.calls} (scoring {len(requests)} requests)", len(requests))
        many = getattr(self.model, "score_many", None)
        try:
            if many is None or len(requests) == 1:
                results = [self.model.score(prompt, options) for prompt, options in requests]
            else:
                results = many(requests)
        except Exception as exc:  # a backend failure ends the planner's LLM use, not the process
            used.errors.append(f"score: {type(exc).__name__}: {exc}")
            return [None] * len(requests)
        finally:
            used.seconds += time.perf_counter() - start
        for result in results:
            used.prompt_tokens += int(getattr(result, "prompt_tokens", 0) or 0)
            method = getattr(result, "method", "logprobs")  # or a server's "ranked-list" fallback
            used.score_methods[method] = used.score_methods.get(method, 0) + 1
        return results

    def generate(self, prompt: str, **kwargs) -> Generation | None:
        used = self.used
        start = time.perf_counter()
        used.calls += 1
        used.generate_calls += 1
        tick(f"LLM call {used.calls} (generating)")
        try:
            result = self.model.generate(prompt, **kwargs)
        except Exception as exc:
            used.errors.append(f"generate: {type(exc).__name__}: {exc}")
            return None
        finally:
            used.seconds += time.perf_counter() - start
        used.prompt_tokens += int(getattr(result, "prompt_tokens", 0) or 0)
        used.completion_tokens += int(getattr(result, "completion_tokens", 0) or 0)
        return result

    def reject(self, rejection: Rejection, where: str = "") -> None:
        used = self.used
        used.rejected += 1
        used.rejected_by_kind[rejection.kind] = used.rejected_by_kind.get(rejection.kind, 0) + 1
        if len(used.rejections) < MAX_REJECTIONS:
            used.rejections.append({**rejection.to_dict(), **({"where": where} if where else {})})

    def usage(self, seconds_total: float = 0.0, details: dict | None = None) -> LLMUsage:
        """What this run used, as ``plan.stats.llm``: a copy of the counts with the model named."""
        used = self.used
        return replace(
            used,
            backend=getattr(self.model, "name", "") or type(self.model).__name__,
            model=getattr(self.model, "model_id", None),
            adapter=getattr(self.model, "adapter", None),
            adapter_kind=self.adapter_kind,
            prompt=self.prompt,
            load_seconds=round(float(self.model.stats.extra.get("load_seconds", 0.0)), 4),
            seconds=round(used.seconds, 4),
            seconds_total=round(seconds_total, 4),
            rejected_by_kind=dict(used.rejected_by_kind),
            score_methods=dict(used.score_methods),
            rejections=list(used.rejections),
            errors=list(used.errors),
            details=dict(details or {}),
        )

    def to_dict(self) -> dict:
        return self.usage().to_dict()


class LanguageSession:
    """The backend (with the adapter :func:`tamp.llm.adapters.adapter_option` picks), the
    few-shot examples, and what the adapter was trained for. A model with an adapter was
    trained on prompts without few-shot examples, so it gets none unless ``examples`` are given."""

    def __init__(self, problem: Problem, backend, adapter: str | bool | None = None, examples=None) -> None:
        from tamp.llm.adapters import (adapter_folder, adapter_kind, adapter_option, adapter_shows_goals, trained_here,
                                       trained_on_templates)
        from tamp.llm.planners.prompts import FewShot, load_fewshot

        self.fewshot = load_fewshot(problem, examples)
        self.account = LLMAccount(resolve_backend(backend, **adapter_option(problem, backend, adapter)))
        model_adapter = getattr(self.account.model, "adapter", None)
        self.adapted = bool(model_adapter)
        # an adapter trained only on instruction-alone next-skill prompts is not shown goal sets
        folder = adapter_folder(problem, model_adapter)
        self.shows_goals = not self.adapted or adapter_shows_goals(folder)
        if self.adapted and examples is None:
            self.fewshot = FewShot(self.fewshot.header, [], self.fewshot.source)
        self.account.prompt = (f"few-shot: {len(self.fewshot.examples)} examples ({self.fewshot.source or 'given'})"
                               if self.fewshot.examples else "zero-shot")  # fmt: skip
        self.account.adapter_kind = adapter_kind(problem, model_adapter)
        # the domain's own adapter, trained on its hand-written templates: scored by ``sum``
        # (decoding.resolve_normalize); one train-llm made from sampled goals scores as the general one
        self.own_templates = trained_here(problem, model_adapter) and trained_on_templates(folder)

    def prompt_pair(self, mode: str, objects, relations: list[str], instruction: str, normalize: str,
                    **kwargs) -> tuple[str, str | None]:  # fmt: skip
        """The ``mode`` prompt (``goals`` or ``plan``) and, for ``normalize="pmi"``, its
        content-free variant: the same prompt with the instruction left empty."""
        from tamp.llm.planners import prompts

        prompt = prompts.build(self.fewshot, mode, objects, relations, instruction, **kwargs)
        null = prompts.build(self.fewshot, mode, objects, relations, "", **kwargs) if normalize == "pmi" else None
        return prompt, null
