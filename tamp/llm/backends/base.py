"""The language-model interface every backend implements: score options, generate text."""

from __future__ import annotations

from abc import ABC, abstractmethod
from dataclasses import dataclass, field

from tamp.registry import Registry


@dataclass
class OptionScore:
    """Log-likelihood of one option given a prompt."""

    option: str
    logprob: float  # summed token log-probability of the option
    mean_logprob: float  # per-token mean (length-normalised)
    tokens: int


@dataclass
class ScoreResult:
    scores: list[OptionScore]
    method: str = "logprobs"  # or "ranked-list" when a server cannot return log-probabilities
    prompt_tokens: int = 0
    seconds: float = 0.0
    note: str = ""


@dataclass
class Generation:
    text: str
    prompt_tokens: int = 0
    completion_tokens: int = 0
    seconds: float = 0.0
    stopped_by: str = ""  # the stop string hit, "length", or "eos"


@dataclass
class LLMStats:
    calls: int = 0
    prompt_tokens: int = 0
    completion_tokens: int = 0
    seconds: float = 0.0
    extra: dict = field(default_factory=dict)


class LanguageModel(ABC):
    """A backend: ``score`` ranks options for a prompt, ``generate`` continues it."""

    name: str = ""

    def __init__(self) -> None:
        self.stats = LLMStats()

    @abstractmethod
    def score(self, prompt: str, options: list[str]) -> ScoreResult:
        """Log-likelihood of each option as the continuation of ``prompt`` (one batched pass)."""

    def score_many(self, requests: list[tuple[str, list[str]]]) -> list[ScoreResult]:
        """:meth:`score` for several ``(prompt, options)`` requests, in order. Backends that can
        answer them in one pass (the local one) override this."""
        return [self.score(prompt, options) for prompt, options in requests]

    @abstractmethod
    def generate(self, prompt: str, *, max_tokens: int = 128, stop: list[str] | None = None, temperature: float = 0.0,
                 seed: int | None = None) -> Generation:  # fmt: skip
        """A continuation of ``prompt``, cut at the first stop string or after ``max_tokens``."""


BACKENDS: Registry[type[LanguageModel]] = Registry("language-model backend")
register_backend = BACKENDS.register
# Each backend module registers itself when imported; the first use of a name imports it.
BACKENDS.register_lazy("local", "tamp.llm.backends.local")
BACKENDS.register_lazy("openai", "tamp.llm.backends.openai")
BACKENDS.register_lazy("replay", "tamp.llm.backends.replay")
