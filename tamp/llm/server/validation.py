"""Validation of the OpenAI request bodies tamp's server reads (stdlib only).

Each field the server reads is checked for type and range; a bad one raises
:class:`RequestError` (HTTP 400 with OpenAI's ``{"error": {"message", "type", "param"}}``).
Fields the server does not read are ignored, as OpenAI does. ``top_p`` is checked but not
applied (the local backend samples from the full distribution).
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

MAX_STOP = 4  # the OpenAI API accepts at most 4 stop strings
MAX_LOGPROBS = 20
CHAT_ROLES = ("system", "developer", "user", "assistant")


class RequestError(Exception):
    """An HTTP error answer: ``status``, a message, and the offending ``param`` (or None)."""

    def __init__(self, message: str, param: str | None = None, status: int = 400,
                 kind: str = "invalid_request_error", code: str | None = None) -> None:  # fmt: skip
        super().__init__(message)
        self.message, self.param, self.status, self.kind, self.code = message, param, status, kind, code

    def body(self) -> dict:
        return error_body(self.message, self.kind, self.param, self.code)


def error_body(message: str, kind: str = "invalid_request_error", param: str | None = None,
               code: str | None = None) -> dict:  # fmt: skip
    return {"error": {"message": message, "type": kind, "param": param, "code": code}}


@dataclass
class Sampling:
    """The generation fields shared by both endpoints (already validated)."""

    max_tokens: int | None  # None: the endpoint's default, capped to the context left
    temperature: float = 1.0
    top_p: float = 1.0
    stop: list[str] = field(default_factory=list)
    seed: int | None = None


@dataclass
class CompletionRequest:
    prompts: list[str]
    sampling: Sampling
    echo: bool = False
    logprobs: int | None = None  # None: no log-probabilities; 0..20: the chosen tokens'


@dataclass
class ChatRequest:
    messages: list[dict[str, str]]
    sampling: Sampling
    logprobs: bool = False


def parse_completion(body: object, *, max_tokens_limit: int, max_prompts: int) -> CompletionRequest:
    body = _object(body)
    prompt = body.get("prompt", "")
    if isinstance(prompt, str):
        prompts = [prompt]
    elif isinstance(prompt, list) and prompt and all(isinstance(p, str) for p in prompt):
        prompts = list(prompt)
    else:  # token-id arrays are valid OpenAI input, but this server only takes text
        raise RequestError("prompt must be a string or a non-empty list of strings", "prompt")
    if len(prompts) > max_prompts:
        raise RequestError(f"prompt lists at most {max_prompts} prompts, got {len(prompts)}", "prompt")
    for name in ("n", "best_of"):
        _only_one(body, name)
    logprobs = body.get("logprobs")
    if logprobs is not None:
        logprobs = _int(logprobs, "logprobs", 0, MAX_LOGPROBS)
    return CompletionRequest(prompts, _sampling(body, max_tokens_limit, ("max_tokens",)),
                             echo=_bool(body, "echo"), logprobs=logprobs)  # fmt: skip


def parse_chat(body: object, *, max_tokens_limit: int) -> ChatRequest:
    body = _object(body)
    messages = body.get("messages")
    if not isinstance(messages, list) or not messages:
        raise RequestError("messages must be a non-empty list of {role, content} objects", "messages")
    clean = []
    for i, message in enumerate(messages):
        if not isinstance(message, dict):
            raise RequestError(f"messages[{i}] must be an object with role and content", f"messages[{i}]")
        role, content = message.get("role"), message.get("content")
        if role not in CHAT_ROLES:
            raise RequestError(f"messages[{i}].role must be one of {', '.join(CHAT_ROLES)}, got {role!r}",
                               f"messages[{i}].role")  # fmt: skip
        if not isinstance(content, str):
            raise RequestError(f"messages[{i}].content must be a string", f"messages[{i}].content")
        clean.append({"role": "system" if role == "developer" else role, "content": content})
    _only_one(body, "n")
    logprobs = _bool(body, "logprobs")
    top = body.get("top_logprobs")
    if top is not None and _int(top, "top_logprobs", 0, MAX_LOGPROBS) > 0:
        # only the chosen tokens' log-probabilities are computed; alternatives are not
        raise RequestError("top_logprobs > 0 is not supported by this server", "top_logprobs")
    # max_completion_tokens replaces the deprecated max_tokens; either is read
    sampling = _sampling(body, max_tokens_limit, ("max_completion_tokens", "max_tokens"))
    return ChatRequest(clean, sampling, logprobs=logprobs)


def _sampling(body: dict, max_tokens_limit: int, token_fields: tuple[str, ...]) -> Sampling:
    if body.get("stream"):
        raise RequestError("stream is not supported by this server", "stream")
    model = body.get("model")
    if model is not None and not isinstance(model, str):
        raise RequestError("model must be a string", "model")
    max_tokens = None
    for name in token_fields:
        if body.get(name) is not None:
            max_tokens = _int(body[name], name, 0, max_tokens_limit)
            break
    stop = body.get("stop")
    if stop is None:
        stops: list[str] = []
    elif isinstance(stop, str):
        stops = [stop]
    elif isinstance(stop, list) and len(stop) <= MAX_STOP and all(isinstance(s, str) for s in stop):
        stops = list(stop)
    else:
        raise RequestError(f"stop must be a string or a list of at most {MAX_STOP} strings", "stop")
    seed = body.get("seed")
    if seed is not None:
        seed = _int(seed, "seed", -(2**63), 2**63 - 1)
    return Sampling(max_tokens=max_tokens, temperature=_number(body, "temperature", 1.0, 0.0, 2.0),
                    top_p=_number(body, "top_p", 1.0, 0.0, 1.0), stop=[s for s in stops if s], seed=seed)  # fmt: skip


def _object(body: object) -> dict:
    if not isinstance(body, dict):
        raise RequestError("the request body must be a JSON object")
    return body


def _int(value: object, name: str, low: int, high: int) -> int:
    # bool is an int subclass in Python, but JSON true is not an integer
    if isinstance(value, bool) or not isinstance(value, int):
        raise RequestError(f"{name} must be an integer, got {value!r}"[:200], name)
    if not low <= value <= high:
        raise RequestError(f"{name} must be between {low} and {high}, got {value}", name)
    return value


def _number(body: dict, name: str, default: float, low: float, high: float) -> float:
    value = body.get(name)
    if value is None:
        return default
    if isinstance(value, bool) or not isinstance(value, (int, float)) or not math.isfinite(value):
        raise RequestError(f"{name} must be a number, got {value!r}"[:200], name)
    if not low <= value <= high:
        raise RequestError(f"{name} must be between {low:g} and {high:g}, got {value:g}", name)
    return float(value)


def _bool(body: dict, name: str) -> bool:
    value = body.get(name)
    if value is None:
        return False
    if not isinstance(value, bool):
        raise RequestError(f"{name} must be a boolean, got {value!r}"[:200], name)
    return value


def _only_one(body: dict, name: str) -> None:
    value = body.get(name)
    if value is not None and (_int(value, name, 1, 2**31) != 1):
        raise RequestError(f"{name} must be 1: this server returns one choice per prompt", name)
