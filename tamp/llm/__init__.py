"""Language-model backends (local SmolLM2, OpenAI-compatible servers, replay cache) by name."""

from tamp.llm.base import BACKENDS, Generation, LanguageModel, LLMStats, OptionScore, ScoreResult, register_backend

__all__ = ["BACKENDS", "Generation", "LLMStats", "LanguageModel", "OptionScore", "ScoreResult", "register_backend"]
