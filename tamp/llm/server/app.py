"""A small OpenAI-compatible HTTP server over any :class:`LanguageModel` (stdlib only).

Endpoints: ``GET /health`` (no key needed), ``GET /v1/models``, ``POST /v1/completions``
(``prompt`` as a string or a list, ``max_tokens``, ``stop``, ``temperature``, ``seed``,
``logprobs``, ``echo``) and ``POST /v1/chat/completions`` (``messages``, ``logprobs``).
Echoed / generated log-probabilities need a model with ``token_logprobs(text, start)`` (the local
backend has it); otherwise they are refused with HTTP 400, as chat-only servers do.

Robustness (limits in :class:`tamp.llm.server.guard.Limits`): bad fields give 400 with
OpenAI's error body (:mod:`tamp.llm.server.validation`); a body over the size cap gives 413
before it is read, one without Content-Length 411; a prompt whose tokens plus ``max_tokens``
exceed the model's context gives 400 before any model work (an absent ``max_tokens`` is
capped to the context left instead); model calls go through a bounded queue, 503 with
Retry-After when it is full, while ``/health`` and ``/v1/models`` never wait for the model.
With an API key every ``/v1`` route needs ``Authorization: Bearer KEY`` (401 otherwise);
without one the server refuses a host beyond loopback unless ``allow_unauthenticated``.

For tests: ``reject_echo=True`` refuses ``echo`` + ``logprobs`` (HTTP 400, like a chat-only
model), ``chat_only=True`` refuses ``/v1/completions`` altogether, ``fail_first=N`` answers
the first N ``/v1`` requests with HTTP 503.

    python -m tamp.llm.server --port 8080            # serves the local SmolLM2 backend
    OPENAI_BASE_URL=http://127.0.0.1:8080/v1 tamp-something --llm openai
"""

from __future__ import annotations

import argparse
import hmac
import io
import json
import os
import socket
import sys
import threading
import time
from dataclasses import dataclass, field
from http.server import BaseHTTPRequestHandler, ThreadingHTTPServer
from typing import Callable
from urllib.parse import urlsplit

from tamp.llm.backends.base import LanguageModel
from tamp.llm.server.guard import DeadlineReader, Limits, ModelQueue, QueueFull, is_loopback
from tamp.llm.server.validation import RequestError, Sampling, error_body, parse_chat, parse_completion

API_KEY_ENV = "TAMP_LLM_API_KEY"
COMPLETION_DEFAULT_TOKENS = 16  # OpenAI's default for /v1/completions
CHAT_DEFAULT_TOKENS = 128
DRAIN_SECONDS, DRAIN_CHUNKS = 1.0, 256  # at most 1 s and 16 MiB read and discarded


@dataclass
class Reply:
    status: int
    body: dict
    headers: dict[str, str] = field(default_factory=dict)


class LLMServer:
    """``with LLMServer(model) as server: ... server.url`` (``http://127.0.0.1:PORT/v1``)."""

    def __init__(self, model: LanguageModel, host: str = "127.0.0.1", port: int = 0, *, model_id: str | None = None,
                 api_key: str | None = None, allow_unauthenticated: bool = False, limits: Limits | None = None,
                 context_window: int | None = None, reject_echo: bool = False, chat_only: bool = False,
                 fail_first: int = 0) -> None:  # fmt: skip
        if not api_key and not allow_unauthenticated and not is_loopback(host):
            raise ValueError(unauthenticated_message(host))
        self.model = model
        self.model_id = model_id or getattr(model, "model_id", None) or model.name or "model"
        self.api_key = api_key or None
        self.limits = limits or Limits()
        self.context = context_window or model_context(model)
        self.reject_echo = reject_echo
        self.chat_only = chat_only
        self.fail_first = fail_first
        self.requests = 0
        self._count_lock = threading.Lock()  # guards ``requests`` only, never held over model work
        self.queue = ModelQueue(self.limits.queue_size)
        self.httpd = _HTTPServer((host, port), _make_handler(self), self.limits.max_connections)
        self.thread: threading.Thread | None = None

    @property
    def port(self) -> int:
        return self.httpd.server_address[1]

    @property
    def url(self) -> str:
        return f"http://{self.httpd.server_address[0]}:{self.port}/v1"

    def start(self) -> "LLMServer":
        self.thread = threading.Thread(target=self.httpd.serve_forever, kwargs={"poll_interval": 0.05}, daemon=True)
        self.thread.start()
        return self

    def stop(self) -> None:
        self.httpd.shutdown()
        self.httpd.server_close()
        if self.thread is not None:
            self.thread.join(timeout=5)

    def __enter__(self) -> "LLMServer":
        return self.start()

    def __exit__(self, *exc) -> None:
        self.stop()

    # -- request handling -----------------------------------------------------------------

    def handle(self, method: str, path: str, headers, read_body: Callable[[int], bytes]) -> Reply:
        """The answer to one request; ``read_body(n)`` reads n body bytes, called only once
        the request passed the key, route and size checks."""
        path = urlsplit(path).path.rstrip("/") or "/"
        try:
            if method == "GET" and path == "/health":
                return Reply(200, {"status": "ok", "queue": {"admitted": self.queue.admitted, "size": self.queue.size}})
            if self.api_key is not None and not self._authorized(headers.get("Authorization") or ""):
                raise RequestError("a valid API key is required: send Authorization: Bearer KEY", status=401,
                                   code="invalid_api_key")  # fmt: skip
            with self._count_lock:
                self.requests += 1
                failing = self.requests <= self.fail_first
            if failing:
                raise RequestError("temporarily unavailable (emulated)", status=503, kind="server_error")
            if method == "GET" and path == "/v1/models":
                return Reply(200, {"object": "list",
                                   "data": [{"id": self.model_id, "object": "model", "owned_by": "tamp"}]})  # fmt: skip
            if method != "POST" or path not in ("/v1/completions", "/v1/chat/completions"):
                raise RequestError(f"no route {method} {path}", status=404, kind="not_found")
            body = self._json(headers, read_body)
            return self._completions(body) if path == "/v1/completions" else self._chat(body)
        except RequestError as exc:
            extra = {"WWW-Authenticate": "Bearer"} if exc.status == 401 else {}
            return Reply(exc.status, exc.body(), extra)
        except QueueFull as exc:
            return Reply(503, error_body(str(exc), "server_error", code="queue_full"),
                         {"Retry-After": str(exc.retry_after)})  # fmt: skip

    def _authorized(self, header: str) -> bool:
        scheme, _, token = header.partition(" ")
        # compare_digest: the time taken does not tell how much of the key was right
        return scheme.lower() == "bearer" and hmac.compare_digest(token.strip().encode(), self.api_key.encode())

    def _json(self, headers, read_body: Callable[[int], bytes]) -> object:
        if headers.get("Transfer-Encoding"):
            raise RequestError("chunked request bodies are not accepted: send Content-Length", status=411)
        length = headers.get("Content-Length")
        if length is None:
            raise RequestError("a Content-Length header is required", status=411)
        try:
            size = int(length)
        except ValueError:
            raise RequestError(f"bad Content-Length {length!r}"[:100]) from None
        if size < 0:
            raise RequestError(f"bad Content-Length {length!r}"[:100])
        if size > self.limits.max_body_bytes:
            raise RequestError(f"the request body is {size} bytes; the limit is {self.limits.max_body_bytes}",
                               status=413)  # fmt: skip
        raw = read_body(size)
        if len(raw) < size:
            raise RequestError(f"the request body ended after {len(raw)} of {size} bytes")
        try:
            return json.loads(raw)
        except (ValueError, RecursionError):  # ValueError covers bad UTF-8 as well
            raise RequestError("the request body is not valid JSON") from None

    def _budget(self, prompt: str, max_tokens: int | None, default: int, param: str, prompt_param: str) -> int:
        """``max_tokens`` once the prompt is known to fit the context (400 when not)."""
        counter = getattr(self.model, "count_tokens", None)
        if self.context is None or counter is None:
            return default if max_tokens is None else max_tokens
        tokens = max(1, counter(prompt))  # an empty prompt still feeds one (BOS) token
        if tokens > self.context:
            raise RequestError(f"the prompt has {tokens} tokens; the model's context is {self.context} tokens",
                               prompt_param, code="context_length_exceeded")  # fmt: skip
        if max_tokens is None:
            return min(default, self.context - tokens)
        if tokens + max_tokens > self.context:
            raise RequestError(f"the model's context is {self.context} tokens, but {tokens} prompt tokens + "
                               f"{max_tokens} max tokens were requested", param,
                               code="context_length_exceeded")  # fmt: skip
        return max_tokens

    def _generate(self, prompt: str, sampling: Sampling, max_tokens: int):
        return self.model.generate(prompt, max_tokens=max_tokens, stop=sampling.stop, temperature=sampling.temperature,
                                   seed=sampling.seed)  # fmt: skip

    def _completions(self, body: object) -> Reply:
        if self.chat_only:
            raise RequestError(f"{self.model_id} is a chat model: use /v1/chat/completions")
        request = parse_completion(body, max_tokens_limit=self.limits.max_tokens, max_prompts=self.limits.max_prompts)
        want_logprobs = request.logprobs is not None
        if want_logprobs and request.echo and self.reject_echo:
            raise RequestError("echo and logprobs are not supported for this model (emulated chat-only model)", "echo")
        if want_logprobs and not hasattr(self.model, "token_logprobs"):
            raise RequestError("logprobs are not supported by this backend", "logprobs")
        # every prompt is checked against the context before the queue is entered
        budgets = [self._budget(p, request.sampling.max_tokens, COMPLETION_DEFAULT_TOKENS, "max_tokens", "prompt")
                   for p in request.prompts]  # fmt: skip
        choices, prompt_tokens, completion_tokens = [], 0, 0
        with self.queue.slot():
            for index, (prompt, max_tokens) in enumerate(zip(request.prompts, budgets)):
                if max_tokens > 0:
                    gen = self._generate(prompt, request.sampling, max_tokens)
                    text, finish = gen.text, ("length" if gen.stopped_by == "length" else "stop")
                    completion_tokens += gen.completion_tokens
                    prompt_tokens += gen.prompt_tokens
                else:
                    text, finish = "", "length"
                lp = None
                if want_logprobs:
                    tokens, offsets, values = self.model.token_logprobs(prompt + text, len(prompt))
                    if not request.echo:
                        keep = [i for i, o in enumerate(offsets) if o >= len(prompt)]
                        tokens = [tokens[i] for i in keep]
                        offsets = [offsets[i] - len(prompt) for i in keep]
                        values = [values[i] for i in keep]
                    lp = {"tokens": tokens, "token_logprobs": values, "text_offset": offsets,
                          "top_logprobs": [None if v is None else {t: v} for t, v in zip(tokens, values)]}  # fmt: skip
                    if max_tokens == 0:
                        prompt_tokens += len(tokens)
                choices.append({"index": index, "text": (prompt + text) if request.echo else text, "logprobs": lp,
                                "finish_reason": finish})  # fmt: skip
        return Reply(200, {"id": f"cmpl-{time.time_ns()}", "object": "text_completion", "created": int(time.time()),
                           "model": self.model_id, "choices": choices,
                           "usage": {"prompt_tokens": prompt_tokens, "completion_tokens": completion_tokens,
                                     "total_tokens": prompt_tokens + completion_tokens}})  # fmt: skip

    def _chat(self, body: object) -> Reply:
        request = parse_chat(body, max_tokens_limit=self.limits.max_tokens)
        if request.logprobs and not hasattr(self.model, "token_logprobs"):
            raise RequestError("logprobs are not supported by this backend", "logprobs")
        if hasattr(self.model, "chat_messages_prompt"):
            prompt = self.model.chat_messages_prompt(request.messages)
        else:
            prompt = "".join(f"{m['role']}: {m['content']}\n" for m in request.messages) + "assistant:"
        param = "max_completion_tokens" if body.get("max_completion_tokens") is not None else "max_tokens"
        max_tokens = self._budget(prompt, request.sampling.max_tokens, CHAT_DEFAULT_TOKENS, param, "messages")
        logprobs = None
        with self.queue.slot():
            gen = self._generate(prompt, request.sampling, max_tokens)
            if request.logprobs:
                tokens, offsets, values = self.model.token_logprobs(prompt + gen.text, len(prompt))
                logprobs = {"content": [{"token": t, "logprob": v, "bytes": list(t.encode()), "top_logprobs": []}
                                        for t, o, v in zip(tokens, offsets, values) if o >= len(prompt)]}  # fmt: skip
        return Reply(200, {"id": f"chatcmpl-{time.time_ns()}", "object": "chat.completion", "created": int(time.time()),
                           "model": self.model_id,
                           "choices": [{"index": 0, "message": {"role": "assistant", "content": gen.text.strip()},
                                        "logprobs": logprobs,
                                        "finish_reason": "length" if gen.stopped_by == "length" else "stop"}],
                           "usage": {"prompt_tokens": gen.prompt_tokens, "completion_tokens": gen.completion_tokens,
                                     "total_tokens": gen.prompt_tokens + gen.completion_tokens}})  # fmt: skip


def model_context(model: LanguageModel) -> int | None:
    """The model's context in tokens (``max_position_embeddings`` of its config), or None."""
    config = getattr(getattr(model, "model", None), "config", None)
    value = getattr(model, "context_window", None) or getattr(config, "max_position_embeddings", None)
    return value if isinstance(value, int) and value > 0 else None


def unauthenticated_message(host: str) -> str:
    return (f"refusing to serve on {host!r} (beyond loopback) without an API key: pass --api-key KEY "
            f"(or set {API_KEY_ENV}), or --allow-unauthenticated")


class _HTTPServer(ThreadingHTTPServer):
    """A thread per connection, at most ``max_connections`` of them: one more is answered
    503 and closed at once, so idle or slow clients cannot exhaust threads."""

    daemon_threads = True
    _BUSY = json.dumps(error_body("too many connections", "server_error")).encode()

    def __init__(self, address, handler, max_connections: int) -> None:
        self._connections = threading.BoundedSemaphore(max_connections)
        super().__init__(address, handler)

    def process_request(self, request, client_address) -> None:
        if not self._connections.acquire(blocking=False):
            try:
                request.settimeout(1.0)
                request.sendall(b"HTTP/1.1 503 Service Unavailable\r\nContent-Type: application/json\r\n"
                                b"Retry-After: 1\r\nConnection: close\r\nContent-Length: %d\r\n\r\n%s"
                                % (len(self._BUSY), self._BUSY))  # fmt: skip
            except OSError:
                pass
            self.shutdown_request(request)
            return
        super().process_request(request, client_address)

    def process_request_thread(self, request, client_address) -> None:
        try:
            super().process_request_thread(request, client_address)
        finally:
            self._connections.release()


def _make_handler(server: LLMServer) -> type[BaseHTTPRequestHandler]:
    limits = server.limits

    class Handler(BaseHTTPRequestHandler):
        protocol_version = "HTTP/1.1"

        def setup(self) -> None:
            super().setup()
            self.rfile.close()  # the stock reader: replaced by one with a per-request deadline
            self._reader = DeadlineReader(self.connection, limits.read_timeout)
            self.rfile = io.BufferedReader(self._reader)

        def handle_one_request(self) -> None:
            self._reader.restart()  # the deadline covers the wait for, and the reading of, one request
            super().handle_one_request()

        def log_message(self, *args) -> None:  # quiet
            pass

        def _dispatch(self, method: str) -> None:
            consumed = []

            def read_body(size: int) -> bytes:
                consumed.append(size)
                return self.rfile.read(size)

            try:
                reply = server.handle(method, self.path, self.headers, read_body)
            except Exception as exc:  # a backend failure is the server's fault: 500
                reply = Reply(500, error_body(f"{type(exc).__name__}: {exc}", "server_error"))
            # a body left unread would be parsed as the next request: close the connection
            length = (self.headers.get("Content-Length") or "0").strip()
            sent_body = self.headers.get("Transfer-Encoding") or length != "0"
            if sent_body and not consumed:
                self.close_connection = True
            raw = json.dumps(reply.body).encode()
            self.connection.settimeout(limits.write_timeout)
            self.send_response(reply.status)
            self.send_header("Content-Type", "application/json")
            self.send_header("Content-Length", str(len(raw)))
            for name, value in reply.headers.items():
                self.send_header(name, value)
            if self.close_connection:
                self.send_header("Connection", "close")
            self.end_headers()
            self.wfile.write(raw)
            if sent_body and not consumed:
                self._drain()

        def _drain(self) -> None:
            """Discard what is left of an unread body for a moment before closing: closing on
            unread bytes resets the connection, and the client could lose the answer."""
            deadline = time.monotonic() + DRAIN_SECONDS
            try:
                self.connection.shutdown(socket.SHUT_WR)
                for _ in range(DRAIN_CHUNKS):
                    left = deadline - time.monotonic()
                    if left <= 0:
                        break
                    self.connection.settimeout(left)
                    if not self.connection.recv(1 << 16):
                        break
            except OSError:
                pass

        def handle_expect_100(self) -> bool:
            # answer 413/411 (or 401/404) instead of "100 Continue" to a body that would be refused
            length = (self.headers.get("Content-Length") or "0").strip()
            if self.headers.get("Transfer-Encoding") or not length.isdigit() or int(length) > limits.max_body_bytes:
                self._dispatch(self.command)
                return False
            return super().handle_expect_100()

        def do_GET(self) -> None:
            self._dispatch("GET")

        def do_POST(self) -> None:
            self._dispatch("POST")

    return Handler


def parse_args(argv: list[str] | None = None) -> argparse.Namespace:
    """The command line, with ``api_key`` from ``--api-key`` or ``TAMP_LLM_API_KEY``; exits 2
    with a one-line error for a host beyond loopback without a key (before any model loads)."""
    defaults = Limits()
    parser = argparse.ArgumentParser(description="Serve a tamp language-model backend over the OpenAI API")
    parser.add_argument("--backend", default=None, help="backend name (default: TAMP_LLM_BACKEND or local)")
    parser.add_argument("--host", default="127.0.0.1")
    parser.add_argument("--port", type=int, default=8080)
    parser.add_argument("--threads", type=int, default=None)
    parser.add_argument("--api-key", default=None, help=f"require Authorization: Bearer KEY (default: {API_KEY_ENV})")
    parser.add_argument("--allow-unauthenticated", action="store_true",
                        help="serve a host beyond loopback without an API key")  # fmt: skip
    parser.add_argument("--max-body-bytes", type=int, default=defaults.max_body_bytes)
    parser.add_argument("--max-tokens", type=int, default=defaults.max_tokens, help="largest max_tokens accepted")
    parser.add_argument("--queue-size", type=int, default=defaults.queue_size,
                        help="model requests admitted at once (running + waiting); 503 beyond")  # fmt: skip
    parser.add_argument("--read-timeout", type=float, default=defaults.read_timeout,
                        help="seconds a client has to send a whole request")  # fmt: skip
    parser.add_argument("--reject-echo", action="store_true", help="emulate a chat-only model")
    args = parser.parse_args(argv)
    args.api_key = args.api_key or os.environ.get(API_KEY_ENV) or None
    if args.api_key is None and not args.allow_unauthenticated and not is_loopback(args.host):
        print(f"tamp.llm.server: {unauthenticated_message(args.host)}", file=sys.stderr)
        sys.exit(2)
    return args


def main(argv: list[str] | None = None) -> None:
    args = parse_args(argv)
    api_key = args.api_key
    from tamp.llm.backends.factory import make_backend

    options = {"threads": args.threads} if args.threads else {}
    model = make_backend(args.backend, **options)
    limits = Limits(max_body_bytes=args.max_body_bytes, max_tokens=args.max_tokens, queue_size=args.queue_size,
                    read_timeout=args.read_timeout)  # fmt: skip
    server = LLMServer(model, args.host, args.port, api_key=api_key, allow_unauthenticated=args.allow_unauthenticated,
                       limits=limits, reject_echo=args.reject_echo)  # fmt: skip
    print(f"serving {server.model_id} at {server.url}" + (" (API key required)" if api_key else ""), flush=True)
    try:
        server.httpd.serve_forever()
    except KeyboardInterrupt:
        pass
    finally:
        server.httpd.server_close()


if __name__ == "__main__":
    main()
