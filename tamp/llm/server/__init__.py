"""An OpenAI-compatible HTTP server for a backend (``python -m tamp.llm.server``): the app,
its request guards (limits, the queue, loopback) and request validation."""

from tamp.llm.server.app import LLMServer, main, parse_args

__all__ = ["LLMServer", "main", "parse_args"]
