"""The LLM wing: everything a language model does in tamp, one folder per part.

- :mod:`tamp.llm.backends`: language-model backends by name (local SmolLM2, OpenAI-compatible
  servers, the replay cache) and the interface a new one implements;
- :mod:`tamp.llm.planners`: the LLM planners over ``tamp.plan`` (saycan, text2motion,
  hierarchical, llmp): prompts, structured decoding, lexical grounding, pruning;
- :mod:`tamp.llm.train`: ``tamp train-llm``, data and LoRA adapters;
- :mod:`tamp.llm.server`: an OpenAI-compatible server for a backend;
- ``adapters/``: the committed general adapter (package data).
"""

from tamp.llm.backends.base import BACKENDS, Generation, LanguageModel, LLMStats, OptionScore, ScoreResult, register_backend

__all__ = ["BACKENDS", "Generation", "LLMStats", "LanguageModel", "OptionScore", "ScoreResult", "register_backend"]
