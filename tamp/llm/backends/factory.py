"""``make_backend(name, **options)``: a language-model backend by name.

The name defaults to ``TAMP_LLM_BACKEND``, else ``local``. Each backend reads its own
options from the environment when they are not given: ``local`` (``TAMP_LLM_MODEL``,
``TAMP_LLM_THREADS``, ``TAMP_LLM_CACHE``, ``TAMP_LLM_DTYPE``), ``openai`` (``OPENAI_BASE_URL``,
``OPENAI_API_KEY``, ``TAMP_LLM_MODEL``), ``replay`` (``path`` / ``TAMP_LLM_REPLAY``,
``inner``, ``mode``). A backend's module is imported on first use of its name
(:data:`tamp.llm.backends.base.BACKENDS` declares them), so the replay backend can build its inner
backend here without an import cycle.
"""

from __future__ import annotations

import os

from tamp.llm.backends.base import BACKENDS, LanguageModel

_ENV = {"base_url": "OPENAI_BASE_URL", "api_key": "OPENAI_API_KEY", "model": "TAMP_LLM_MODEL",
        "threads": "TAMP_LLM_THREADS", "cache_dir": "TAMP_LLM_CACHE", "dtype": "TAMP_LLM_DTYPE"}  # fmt: skip


def backend_options(**options) -> dict:
    """``options`` with the unset ones filled from the environment (documented names)."""
    out = dict(options)
    for key, env in _ENV.items():
        if out.get(key) is None and os.environ.get(env):
            out[key] = os.environ[env]
    if out.get("threads") is not None:
        out["threads"] = int(out["threads"])
    return out


def make_backend(name: str | None = None, **options) -> LanguageModel:
    name = name or os.environ.get("TAMP_LLM_BACKEND") or "local"
    cls = BACKENDS.get(name)
    return cls(**backend_options(**options))


__all__ = ["make_backend", "backend_options"]
