"""A small OpenAI-compatible HTTP server over any :class:`LanguageModel` (stdlib only).

Endpoints: ``GET /v1/models``, ``POST /v1/completions`` (``prompt`` as a string or a list,
``max_tokens``, ``stop``, ``temperature``, ``seed``, ``logprobs``, ``echo``) and
``POST /v1/chat/completions`` (``messages``). Echoed / generated log-probabilities need a
model with ``token_logprobs(text)`` (the local backend has it); otherwise they are refused
with HTTP 400, as chat-only servers do.

For tests: ``reject_echo=True`` refuses ``echo`` + ``logprobs`` (HTTP 400, like a chat-only
model), ``chat_only=True`` refuses ``/v1/completions`` altogether, ``fail_first=N`` answers
the first N requests with HTTP 503.

    python -m tamp.llm.server --port 8080            # serves the local SmolLM2 backend
    OPENAI_BASE_URL=http://127.0.0.1:8080/v1 tamp-something --llm openai
"""

from __future__ import annotations

import argparse
import json
import threading
import time
from http.server import BaseHTTPRequestHandler, ThreadingHTTPServer

from tamp.llm.base import LanguageModel


class LLMServer:
    """``with LLMServer(model) as server: ... server.url`` (``http://127.0.0.1:PORT/v1``)."""

    def __init__(self, model: LanguageModel, host: str = "127.0.0.1", port: int = 0, *, model_id: str | None = None,
                 reject_echo: bool = False, chat_only: bool = False, fail_first: int = 0) -> None:  # fmt: skip
        self.model = model
        self.model_id = model_id or getattr(model, "model_id", None) or model.name or "model"
        self.reject_echo = reject_echo
        self.chat_only = chat_only
        self.fail_first = fail_first
        self.requests = 0
        self.lock = threading.Lock()  # one model call at a time
        self.httpd = ThreadingHTTPServer((host, port), _make_handler(self))
        self.httpd.daemon_threads = True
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

    # -- request handling (returns (status, json body)) -----------------------------------

    def handle(self, method: str, path: str, body: dict | None) -> tuple[int, dict]:
        with self.lock:
            self.requests += 1
            if self.requests <= self.fail_first:
                return 503, _error("temporarily unavailable (emulated)", "server_error")
        path = path.split("?")[0].rstrip("/")
        if method == "GET" and path == "/v1/models":
            return 200, {"object": "list", "data": [{"id": self.model_id, "object": "model", "owned_by": "tamp"}]}
        if method != "POST" or path not in ("/v1/completions", "/v1/chat/completions"):
            return 404, _error(f"no route {method} {path}", "not_found")
        if not isinstance(body, dict):
            return 400, _error("the request body must be a JSON object")
        try:
            if path == "/v1/completions":
                return self._completions(body)
            return self._chat(body)
        except (TypeError, ValueError, KeyError) as exc:
            return 400, _error(f"bad request: {exc}")

    def _completions(self, body: dict) -> tuple[int, dict]:
        if self.chat_only:
            return 400, _error(f"{self.model_id} is a chat model: use /v1/chat/completions")
        prompts = body.get("prompt", "")
        prompts = [prompts] if isinstance(prompts, str) else list(prompts)
        if not all(isinstance(p, str) for p in prompts):
            return 400, _error("prompt must be a string or a list of strings")
        max_tokens = int(body.get("max_tokens", 16) if body.get("max_tokens") is not None else 16)
        echo = bool(body.get("echo", False))
        logprobs = body.get("logprobs")
        stop = body.get("stop") or []
        stop = [stop] if isinstance(stop, str) else list(stop)
        temperature = float(body.get("temperature", 1.0) if body.get("temperature") is not None else 1.0)
        seed = body.get("seed")
        want_logprobs = logprobs is not None and logprobs is not False
        if want_logprobs and echo and self.reject_echo:
            return 400, _error("echo and logprobs are not supported for this model (emulated chat-only model)")
        if want_logprobs and not hasattr(self.model, "token_logprobs"):
            return 400, _error("logprobs are not supported by this backend")
        choices, prompt_tokens, completion_tokens = [], 0, 0
        for index, prompt in enumerate(prompts):
            with self.lock:
                if max_tokens > 0:
                    gen = self.model.generate(prompt, max_tokens=max_tokens, stop=stop, temperature=temperature,
                                              seed=seed)  # fmt: skip
                    text, finish = gen.text, ("length" if gen.stopped_by == "length" else "stop")
                    completion_tokens += gen.completion_tokens
                    prompt_tokens += gen.prompt_tokens
                else:
                    text, finish = "", "length"
                lp = None
                if want_logprobs:
                    tokens, offsets, values = self.model.token_logprobs(prompt + text)
                    if not echo:
                        keep = [i for i, o in enumerate(offsets) if o >= len(prompt)]
                        tokens = [tokens[i] for i in keep]
                        offsets = [offsets[i] - len(prompt) for i in keep]
                        values = [values[i] for i in keep]
                    lp = {"tokens": tokens, "token_logprobs": values, "text_offset": offsets,
                          "top_logprobs": [None if v is None else {t: v} for t, v in zip(tokens, values)]}  # fmt: skip
                    if max_tokens == 0:
                        prompt_tokens += len(tokens)
            choices.append({"index": index, "text": (prompt + text) if echo else text, "logprobs": lp,
                            "finish_reason": finish})  # fmt: skip
        return 200, {"id": f"cmpl-{time.time_ns()}", "object": "text_completion", "created": int(time.time()),
                     "model": self.model_id, "choices": choices,
                     "usage": {"prompt_tokens": prompt_tokens, "completion_tokens": completion_tokens,
                               "total_tokens": prompt_tokens + completion_tokens}}  # fmt: skip

    def _chat(self, body: dict) -> tuple[int, dict]:
        messages = body.get("messages")
        if not isinstance(messages, list) or not messages:
            return 400, _error("messages must be a non-empty list")
        messages = [{"role": str(m.get("role", "user")), "content": str(m.get("content", ""))} for m in messages]
        if hasattr(self.model, "chat_messages_prompt"):
            prompt = self.model.chat_messages_prompt(messages)
        else:
            prompt = "".join(f"{m['role']}: {m['content']}\n" for m in messages) + "assistant:"
        stop = body.get("stop") or []
        stop = [stop] if isinstance(stop, str) else list(stop)
        max_tokens = body.get("max_tokens") or body.get("max_completion_tokens") or 128
        temperature = float(body.get("temperature", 1.0) if body.get("temperature") is not None else 1.0)
        with self.lock:
            gen = self.model.generate(prompt, max_tokens=int(max_tokens), stop=stop, temperature=temperature,
                                      seed=body.get("seed"))  # fmt: skip
        return 200, {"id": f"chatcmpl-{time.time_ns()}", "object": "chat.completion", "created": int(time.time()),
                     "model": self.model_id,
                     "choices": [{"index": 0, "message": {"role": "assistant", "content": gen.text.strip()},
                                  "finish_reason": "length" if gen.stopped_by == "length" else "stop"}],
                     "usage": {"prompt_tokens": gen.prompt_tokens, "completion_tokens": gen.completion_tokens,
                               "total_tokens": gen.prompt_tokens + gen.completion_tokens}}  # fmt: skip


def _error(message: str, kind: str = "invalid_request_error") -> dict:
    return {"error": {"message": message, "type": kind}}


def _make_handler(server: LLMServer):
    class Handler(BaseHTTPRequestHandler):
        protocol_version = "HTTP/1.1"

        def log_message(self, *args) -> None:  # quiet
            pass

        def _reply(self, status: int, payload: dict) -> None:
            raw = json.dumps(payload).encode()
            self.send_response(status)
            self.send_header("Content-Type", "application/json")
            self.send_header("Content-Length", str(len(raw)))
            self.end_headers()
            self.wfile.write(raw)

        def _body(self) -> dict | None:
            length = int(self.headers.get("Content-Length") or 0)
            if not length:
                return None
            try:
                return json.loads(self.rfile.read(length))
            except ValueError:
                return None

        def do_GET(self) -> None:
            self._reply(*server.handle("GET", self.path, None))

        def do_POST(self) -> None:
            body = self._body()
            try:
                status, payload = server.handle("POST", self.path, body)
            except Exception as exc:  # a backend failure is the server's fault: 500
                status, payload = 500, _error(f"{type(exc).__name__}: {exc}", "server_error")
            self._reply(status, payload)

    return Handler


def main(argv: list[str] | None = None) -> None:
    from tamp.llm.factory import make_backend

    parser = argparse.ArgumentParser(description="Serve a tamp language-model backend over the OpenAI API")
    parser.add_argument("--backend", default=None, help="backend name (default: TAMP_LLM_BACKEND or local)")
    parser.add_argument("--host", default="127.0.0.1")
    parser.add_argument("--port", type=int, default=8080)
    parser.add_argument("--threads", type=int, default=None)
    parser.add_argument("--reject-echo", action="store_true", help="emulate a chat-only model")
    args = parser.parse_args(argv)
    options = {"threads": args.threads} if args.threads else {}
    model = make_backend(args.backend, **options)
    server = LLMServer(model, args.host, args.port, reject_echo=args.reject_echo)
    print(f"serving {server.model_id} at {server.url}", flush=True)
    try:
        server.httpd.serve_forever()
    except KeyboardInterrupt:
        pass
    finally:
        server.httpd.server_close()


if __name__ == "__main__":
    main()
