"""The ``openai`` backend: any OpenAI-compatible HTTP server (llama.cpp, vLLM, Ollama, hosted).

Only the standard library (urllib). Options, each falling back to the environment:
``base_url`` (``OPENAI_BASE_URL``, default ``https://api.openai.com/v1``; a URL without a
path gets ``/v1``), ``model`` (``TAMP_LLM_MODEL``, else the first of ``/v1/models``),
``api_key`` (``OPENAI_API_KEY``). Connection errors, timeouts, HTTP 429 and 5xx are retried
with exponential backoff (``retries`` attempts in all, ``backoff`` seconds doubled each time).

``score`` asks ``/completions`` for ``prompt + option`` (all options in one request) with
``echo=True, logprobs=1, max_tokens=0`` and sums the log-probabilities of the tokens holding
at least one option character (by ``text_offset``). A server that refuses (a 4xx: chat-only
models cannot echo log-probabilities) is asked once, on the chat endpoint, for the options
ranked from most to least likely; rank ``r`` (0-based) becomes the pseudo log-probability
``log((1/(r+1)) / H_n)`` and the result says ``method="ranked-list"`` with a note.
"""

from __future__ import annotations

import json
import math
import os
import re
import socket
import time
import urllib.error
import urllib.parse
import urllib.request

from tamp.errors import TampError
from tamp.llm.backends.base import Generation, LanguageModel, OptionScore, ScoreResult, register_backend

DEFAULT_BASE_URL = "https://api.openai.com/v1"


class HTTPStatusError(TampError):
    """A non-retryable HTTP answer (4xx other than 429), or retries exhausted on a status."""

    def __init__(self, message: str, status: int, url: str) -> None:
        super().__init__(message)
        self.status = status
        self.url = url


def _normalise_base(url: str) -> str:
    url = url.rstrip("/")
    parts = urllib.parse.urlsplit(url)
    if parts.scheme not in ("http", "https") or not parts.netloc:
        raise TampError(f"OpenAI base URL {url!r} is not an http(s) URL (e.g. http://127.0.0.1:8080/v1)")
    if parts.path in ("", "/"):
        url += "/v1"
    return url


@register_backend("openai")
class OpenAIModel(LanguageModel):
    name = "openai"

    def __init__(self, base_url: str | None = None, model: str | None = None, api_key: str | None = None, *,
                 timeout: float = 60.0, retries: int = 4, backoff: float = 0.5, chat: bool | None = None,
                 **_ignored) -> None:  # fmt: skip
        super().__init__()
        self.base_url = _normalise_base(base_url or os.environ.get("OPENAI_BASE_URL") or DEFAULT_BASE_URL)
        self.api_key = api_key if api_key is not None else os.environ.get("OPENAI_API_KEY", "")
        self.timeout = float(timeout)
        self.retries = max(int(retries), 1)
        self.backoff = float(backoff)
        self._model = model or os.environ.get("TAMP_LLM_MODEL") or None
        # None: not known yet; False: the server refused (we then use the chat endpoint).
        self._echo_ok: bool | None = None
        self._completions_ok: bool | None = None if chat is None else (not chat)
        self.stats.extra.update(retries=0, requests=0)

    # -- HTTP ------------------------------------------------------------------------------

    def _request(self, method: str, path: str, body: dict | None = None) -> dict:
        url = self.base_url + path
        data = json.dumps(body).encode() if body is not None else None
        headers = {"Content-Type": "application/json", "Accept": "application/json"}
        if self.api_key:
            headers["Authorization"] = f"Bearer {self.api_key}"
        last = ""
        for attempt in range(self.retries):
            if attempt:
                self.stats.extra["retries"] += 1
                time.sleep(self.backoff * 2 ** (attempt - 1))
            self.stats.extra["requests"] += 1
            request = urllib.request.Request(url, data=data, headers=headers, method=method)
            try:
                with urllib.request.urlopen(request, timeout=self.timeout) as response:
                    raw = response.read()
            except urllib.error.HTTPError as exc:
                detail = _error_detail(exc)
                if exc.code == 429 or exc.code >= 500:
                    last = f"HTTP {exc.code} {exc.reason}: {detail}"
                    continue
                message = f"{method} {url}: HTTP {exc.code} {exc.reason}: {detail}"
                raise HTTPStatusError(message, exc.code, url) from None
            except (urllib.error.URLError, ConnectionError, socket.timeout, TimeoutError) as exc:
                reason = getattr(exc, "reason", exc)
                last = f"cannot connect ({reason})"
                continue
            try:
                return json.loads(raw)
            except ValueError:
                raise TampError(f"{method} {url}: the answer is not JSON: {raw[:200]!r}") from None
        raise TampError(f"{method} {url}: {last} (gave up after {self.retries} attempt(s))")

    @property
    def model(self) -> str:
        if self._model is None:
            data = self._request("GET", "/models").get("data") or []
            if not data:
                raise TampError(f"{self.base_url}/models lists no model; pass model= or set TAMP_LLM_MODEL")
            self._model = data[0]["id"]
        return self._model

    @property
    def model_id(self) -> str:
        return self.model

    # -- scoring ---------------------------------------------------------------------------

    def score(self, prompt: str, options: list[str]) -> ScoreResult:
        started = time.perf_counter()
        result = None
        refusal = ""
        if self._echo_ok is not False and options:
            try:
                result = self._score_echo(prompt, options)
                self._echo_ok = True
            except HTTPStatusError as exc:
                self._echo_ok = False
                refusal = exc.message
            except _NoLogprobs as exc:
                self._echo_ok = False
                refusal = str(exc)
        if result is None:
            result = self._score_ranked(prompt, options, refusal)
        result.seconds = time.perf_counter() - started
        self.stats.calls += 1
        self.stats.seconds += result.seconds
        return result

    def _score_echo(self, prompt: str, options: list[str]) -> ScoreResult:
        texts = [prompt + o for o in options]
        body = {"model": self.model, "prompt": texts, "max_tokens": 0, "echo": True, "logprobs": 1,
                "temperature": 0.0}  # fmt: skip
        answer = self._request("POST", "/completions", body)
        choices = sorted(answer.get("choices") or [], key=lambda c: c.get("index", 0))
        if len(choices) != len(options):
            raise _NoLogprobs(f"the server answered {len(choices)} choices for {len(options)} prompts")
        scores = []
        prompt_tokens = 0
        cut = len(prompt)
        for option, text, choice in zip(options, texts, choices):
            lp = choice.get("logprobs") or {}
            tokens, offsets, values = lp.get("tokens"), lp.get("text_offset"), lp.get("token_logprobs")
            if not tokens or offsets is None or values is None:
                raise _NoLogprobs("the server returned no echoed log-probabilities")
            total, count, before = 0.0, 0, 0
            for i, (start, value) in enumerate(zip(offsets, values)):
                if start >= len(text):
                    break  # a generated token (servers that insist on max_tokens >= 1)
                end = offsets[i + 1] if i + 1 < len(offsets) else len(text)
                if end > cut:
                    if value is None:
                        raise _NoLogprobs("the server gave no log-probability for an option token")
                    total += float(value)
                    count += 1
                else:
                    before += 1
            prompt_tokens = max(prompt_tokens, before)
            scores.append(OptionScore(option, total, total / count if count else 0.0, count))
        usage = answer.get("usage") or {}
        self.stats.prompt_tokens += int(usage.get("prompt_tokens") or 0)
        return ScoreResult(scores=scores, method="logprobs", prompt_tokens=prompt_tokens)

    def _score_ranked(self, prompt: str, options: list[str], refusal: str) -> ScoreResult:
        n = len(options)
        if n == 0:
            return ScoreResult(scores=[], method="ranked-list", note="no options")
        listing = "\n".join(f"{i + 1}. {o.strip()}" for i, o in enumerate(options))
        user = (f"Text:\n{prompt}\n\nWhich option is the most likely continuation of the text? Options:\n{listing}\n\n"
                f"Answer with all {n} option numbers, most likely first, separated by commas (e.g. "
                f"{', '.join(str(i + 1) for i in range(min(n, 3)))}). Answer with the numbers only.")  # fmt: skip
        messages = [{"role": "system", "content": "You rank options. You answer with numbers only."},
                    {"role": "user", "content": user}]  # fmt: skip
        reply = self._chat(messages, max_tokens=4 * n + 8, temperature=0.0, seed=0)
        order = parse_ranking(reply.text, n)
        harmonic = sum(1.0 / (r + 1) for r in range(n))
        pseudo = {index: math.log((1.0 / (rank + 1)) / harmonic) for rank, index in enumerate(order)}
        scores = [OptionScore(o, pseudo[i], pseudo[i], 0) for i, o in enumerate(options)]
        note = ("ranked-list: the server cannot return log-probabilities for echoed text"
                + (f" ({refusal})" if refusal else "")
                + "; the chat endpoint ranked the options and rank r became log((1/(r+1))/H_n)")  # fmt: skip
        return ScoreResult(scores=scores, method="ranked-list", prompt_tokens=reply.prompt_tokens, note=note)

    # -- generation ------------------------------------------------------------------------

    def generate(self, prompt: str, *, max_tokens: int = 128, stop: list[str] | None = None, temperature: float = 0.0,
                 seed: int | None = None) -> Generation:  # fmt: skip
        started = time.perf_counter()
        stop = [s for s in (stop or []) if s]
        result = None
        if self._completions_ok is not False:
            body = {"model": self.model, "prompt": prompt, "max_tokens": int(max_tokens), "temperature": temperature}
            if stop:
                body["stop"] = stop[:4]  # the OpenAI API accepts at most 4
            if seed is not None:
                body["seed"] = int(seed)
            try:
                answer = self._request("POST", "/completions", body)
                self._completions_ok = True
                choice = (answer.get("choices") or [{}])[0]
                usage = answer.get("usage") or {}
                result = Generation(text=choice.get("text") or "", prompt_tokens=int(usage.get("prompt_tokens") or 0),
                                    completion_tokens=int(usage.get("completion_tokens") or 0),
                                    stopped_by=_finish(choice.get("finish_reason")))  # fmt: skip
            except HTTPStatusError:
                self._completions_ok = False
        if result is None:
            result = self._chat([{"role": "user", "content": prompt}], max_tokens=max_tokens, stop=stop,
                                temperature=temperature, seed=seed, count=False)  # fmt: skip
        result = _apply_stop(result, stop)
        result.seconds = time.perf_counter() - started
        self.stats.calls += 1
        self.stats.prompt_tokens += result.prompt_tokens
        self.stats.completion_tokens += result.completion_tokens
        self.stats.seconds += result.seconds
        return result

    def _chat(self, messages: list[dict], *, max_tokens: int, stop: list[str] | None = None, temperature: float = 0.0,
              seed: int | None = None, count: bool = True) -> Generation:  # fmt: skip
        body = {"model": self.model, "messages": messages, "max_tokens": int(max_tokens), "temperature": temperature}
        if stop:
            body["stop"] = stop[:4]
        if seed is not None:
            body["seed"] = int(seed)
        answer = self._request("POST", "/chat/completions", body)
        choice = (answer.get("choices") or [{}])[0]
        usage = answer.get("usage") or {}
        gen = Generation(text=(choice.get("message") or {}).get("content") or "",
                         prompt_tokens=int(usage.get("prompt_tokens") or 0),
                         completion_tokens=int(usage.get("completion_tokens") or 0),
                         stopped_by=_finish(choice.get("finish_reason")))  # fmt: skip
        if count:
            self.stats.prompt_tokens += gen.prompt_tokens
            self.stats.completion_tokens += gen.completion_tokens
        return gen


class _NoLogprobs(Exception):
    pass


def parse_ranking(text: str, n: int) -> list[int]:
    """0-based option indices in the order a reply names them (1-based numbers); options the
    reply leaves out follow in their original order."""
    order: list[int] = []
    for match in re.finditer(r"\d+", text):
        i = int(match.group()) - 1
        if 0 <= i < n and i not in order:
            order.append(i)
    return order + [i for i in range(n) if i not in order]


def _finish(reason: str | None) -> str:
    return {"stop": "stop", "length": "length", None: ""}.get(reason, str(reason))


def _apply_stop(gen: Generation, stop: list[str]) -> Generation:
    cut = [(gen.text.find(s), s) for s in stop if s in gen.text]
    if cut:
        index, s = min(cut)
        gen.text = gen.text[:index]
        gen.stopped_by = s
    return gen


def _error_detail(exc: urllib.error.HTTPError) -> str:
    try:
        raw = exc.read()[:500].decode("utf-8", "replace")
    except Exception:  # pragma: no cover
        return ""
    try:
        error = json.loads(raw).get("error")
        if isinstance(error, dict):
            return str(error.get("message") or error)
        if error:
            return str(error)
    except (ValueError, AttributeError):
        pass
    return raw.strip()


__all__ = ["OpenAIModel", "HTTPStatusError", "parse_ranking"]
