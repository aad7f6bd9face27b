"""tamp's OpenAI-compatible server under bad input, big bodies, long prompts, a full queue,
slow clients and concurrent load: real SmolLM2-135M, real HTTP on 127.0.0.1 only."""

from __future__ import annotations

import http.client
import json
import os
import socket
import subprocess
import sys
import threading
import time
from concurrent.futures import ThreadPoolExecutor
from dataclasses import dataclass

import pytest

from tamp.errors import TampError
from tamp.llm.backends.base import Generation, LanguageModel, ScoreResult
from tamp.llm.backends.factory import make_backend
from tamp.llm.backends.openai import OpenAIModel
from tamp.llm.server import LLMServer, parse_args
from tamp.llm.server.guard import Limits, is_loopback

COUNTING = "1, 2, 3, 4, 5, 6,"  # greedy SmolLM2 keeps counting: a generation that never stops early


@pytest.fixture(scope="module")
def local():
    return make_backend("local", threads=1, dtype="float32")


@pytest.fixture(scope="module")
def server(local):
    with LLMServer(local) as srv:
        yield srv


@dataclass
class Answer:
    status: int
    body: dict
    headers: dict[str, str]
    seconds: float


def call(srv: LLMServer, method: str, path: str, body: object = None, headers: dict | None = None,
         raw: bytes | None = None, timeout: float = 60) -> Answer:  # fmt: skip
    """One request on a fresh connection to the server (always 127.0.0.1)."""
    data = raw if raw is not None else (json.dumps(body).encode() if body is not None else None)
    started = time.perf_counter()
    conn = http.client.HTTPConnection("127.0.0.1", srv.port, timeout=timeout)
    try:
        conn.request(method, path, body=data, headers={"Content-Type": "application/json", **(headers or {})})
        response = conn.getresponse()
        payload = response.read()
        return Answer(response.status, json.loads(payload) if payload else {},
                      {k.lower(): v for k, v in response.getheaders()}, time.perf_counter() - started)  # fmt: skip
    finally:
        conn.close()


def wait_until(predicate, seconds: float = 10.0) -> None:
    deadline = time.monotonic() + seconds
    while not predicate():
        assert time.monotonic() < deadline, "timed out waiting"
        time.sleep(0.01)


def read_answer(sock: socket.socket) -> str:
    """A whole HTTP answer from a raw socket (headers and body may come in separate packets)."""
    data = b""
    while b"\r\n\r\n" not in data or len(data.split(b"\r\n\r\n", 1)[1]) < _length(data):
        chunk = sock.recv(65536)
        if not chunk:
            break
        data += chunk
    return data.decode()


def _length(data: bytes) -> int:
    for line in data.split(b"\r\n\r\n", 1)[0].split(b"\r\n"):
        if line.lower().startswith(b"content-length:"):
            return int(line.split(b":", 1)[1])
    return 0


def assert_error(answer: Answer, status: int, param: str | None = None) -> None:
    assert answer.status == status, answer.body
    error = answer.body["error"]
    assert isinstance(error["message"], str) and error["message"] and "type" in error and "param" in error
    if param is not None:
        assert error["param"] == param, error


# -- validation ---------------------------------------------------------------------------------

C, CHAT = "/v1/completions", "/v1/chat/completions"
USER = [{"role": "user", "content": "Hi"}]
BAD = [
    (C, {"prompt": 5}, "prompt"), (C, {"prompt": [1, 2]}, "prompt"), (C, {"prompt": []}, "prompt"),
    (C, {"prompt": "x", "max_tokens": -1}, "max_tokens"), (C, {"prompt": "x", "max_tokens": "5"}, "max_tokens"),
    (C, {"prompt": "x", "max_tokens": 1.5}, "max_tokens"), (C, {"prompt": "x", "max_tokens": True}, "max_tokens"),
    (C, {"prompt": "x", "max_tokens": 10**6}, "max_tokens"),
    (C, {"prompt": "x", "temperature": "hot"}, "temperature"), (C, {"prompt": "x", "temperature": -0.1}, "temperature"),
    (C, {"prompt": "x", "temperature": 2.5}, "temperature"), (C, {"prompt": "x", "top_p": 1.5}, "top_p"),
    (C, {"prompt": "x", "n": 2}, "n"), (C, {"prompt": "x", "n": "1"}, "n"),
    (C, {"prompt": "x", "best_of": 3}, "best_of"),
    (C, {"prompt": "x", "stop": 5}, "stop"), (C, {"prompt": "x", "stop": ["a"] * 5}, "stop"),
    (C, {"prompt": "x", "stop": [1]}, "stop"),
    (C, {"prompt": "x", "logprobs": "x"}, "logprobs"), (C, {"prompt": "x", "logprobs": 21}, "logprobs"),
    (C, {"prompt": "x", "logprobs": -1}, "logprobs"), (C, {"prompt": "x", "logprobs": True}, "logprobs"),
    (C, {"prompt": "x", "echo": "yes"}, "echo"), (C, {"prompt": "x", "seed": "1"}, "seed"),
    (C, {"prompt": "x", "seed": 1.5}, "seed"), (C, {"prompt": "x", "model": 5}, "model"),
    (C, {"prompt": "x", "stream": True}, "stream"),
    (CHAT, {}, "messages"), (CHAT, {"messages": []}, "messages"), (CHAT, {"messages": ["hi"]}, "messages[0]"),
    (CHAT, {"messages": [{"role": "user"}]}, "messages[0].content"),
    (CHAT, {"messages": [*USER, {"role": "assistant", "content": 5}]}, "messages[1].content"),
    (CHAT, {"messages": [{"role": "robot", "content": "x"}]}, "messages[0].role"),
    (CHAT, {"messages": USER, "logprobs": "x"}, "logprobs"),
    (CHAT, {"messages": USER, "top_logprobs": 2}, "top_logprobs"),
    (CHAT, {"messages": USER, "max_completion_tokens": -1}, "max_completion_tokens"),
    (CHAT, {"messages": USER, "max_tokens": -1}, "max_tokens"), (CHAT, {"messages": USER, "n": 3}, "n"),
    (CHAT, {"messages": USER, "temperature": None, "stop": {"a": 1}}, "stop"),
]  # fmt: skip


@pytest.mark.parametrize("path,body,param", BAD, ids=[f"{p[4:]}-{param}-{i}" for i, (p, _, param) in enumerate(BAD)])
def test_each_bad_field_is_a_400_naming_it_before_any_generation(server, local, path, body, param):
    calls = local.stats.calls
    answer = call(server, "POST", path, {"model": "smollm2", **body} if "model" not in body else body)
    assert_error(answer, 400, param)
    assert answer.seconds < 2.0 and local.stats.calls == calls  # refused without model work


def test_bodies_that_are_not_json_objects_and_unknown_fields(server):
    assert_error(call(server, "POST", C, raw=b"{not json"), 400)
    assert_error(call(server, "POST", C, raw=b"\xff\xfe"), 400)
    assert_error(call(server, "POST", C, [1, 2]), 400)
    assert_error(call(server, "GET", "/v1/nothing"), 404)
    # unknown fields are ignored, as OpenAI does; logprobs 0 and 20 are in range
    ok = call(server, "POST", C, {"prompt": "Hi", "max_tokens": 1, "frobnicate": {"x": 1}, "logprobs": 0,
                                  "temperature": 0})  # fmt: skip
    assert ok.status == 200 and ok.body["choices"][0]["logprobs"]["token_logprobs"]
    # sampled completions: every generated character is covered by a reported token, also when
    # the completion would merge with the prompt on re-encoding (seed 8 samples "ly" after "Hi")
    for seed in (8, 254, 0, 1):
        choice = call(server, "POST", C, {"prompt": "Hi", "max_tokens": 1, "logprobs": 0, "seed": seed,
                                          "temperature": 1}).body["choices"][0]  # fmt: skip
        lp = choice["logprobs"]
        assert "".join(lp["tokens"]) == choice["text"] and len(lp["token_logprobs"]) == len(lp["tokens"])
    chat = call(server, "POST", CHAT, {"messages": USER, "max_tokens": 2, "logprobs": True, "temperature": 0})
    assert chat.status == 200 and len(chat.body["choices"][0]["logprobs"]["content"]) >= 1


# -- size and context ---------------------------------------------------------------------------


def test_oversized_or_unsized_bodies_are_refused_before_reading(server):
    cap = server.limits.max_body_bytes
    with socket.create_connection(("127.0.0.1", server.port), timeout=5) as sock:
        # headers only: an answer that comes without the body being sent was decided from them
        sock.sendall(f"POST {C} HTTP/1.1\r\nHost: x\r\nContent-Length: {2 * cap}\r\n\r\n".encode())
        head = read_answer(sock)
    assert head.startswith("HTTP/1.1 413") and "Connection: close" in head and '"param": null' in head
    assert_error(call(server, "POST", C, raw=b"x" * (cap + 1)), 413)
    with socket.create_connection(("127.0.0.1", server.port), timeout=5) as sock:
        chunked = "Transfer-Encoding: chunked\r\n\r\n5\r\nhello\r\n0\r\n\r\n"
        sock.sendall(f"POST {C} HTTP/1.1\r\nHost: x\r\n{chunked}".encode())
        assert read_answer(sock).startswith("HTTP/1.1 411")
    with socket.create_connection(("127.0.0.1", server.port), timeout=5) as sock:
        sock.sendall(f"POST {C} HTTP/1.1\r\nHost: x\r\n\r\n".encode())
        assert read_answer(sock).startswith("HTTP/1.1 411")
    assert call(server, "GET", "/health").status == 200


def test_a_prompt_over_the_context_is_a_400_before_model_work(server, local):
    assert server.context == local.model.config.max_position_embeddings == 8192
    calls = local.stats.calls
    long = "word " * 9000  # about 9000 tokens
    answer = call(server, "POST", C, {"prompt": long, "max_tokens": 1})
    assert_error(answer, 400, "prompt")
    assert answer.body["error"]["code"] == "context_length_exceeded" and answer.seconds < 3.0
    fits_alone = "word " * 7900  # fits, but not with 1000 more tokens: refused, not truncated
    assert_error(call(server, "POST", C, {"prompt": ["Hi", fits_alone], "max_tokens": 1000}), 400, "max_tokens")
    chat = call(server, "POST", CHAT, {"messages": [{"role": "user", "content": long}]})
    assert_error(chat, 400, "messages")
    assert local.stats.calls == calls


class _WordModel(LanguageModel):
    """Counts words as tokens in a 20-token context; records what generation was asked."""

    name, model_id, context_window = "words", "words-1", 20

    def __init__(self) -> None:
        super().__init__()
        self.asked: list[int] = []

    def count_tokens(self, text: str) -> int:
        return len(text.split())

    def score(self, prompt, options):
        return ScoreResult([])

    def generate(self, prompt, *, max_tokens=128, stop=None, temperature=0.0, seed=None):
        self.asked.append(max_tokens)
        return Generation(" x" * max_tokens, self.count_tokens(prompt), max_tokens, stopped_by="length")


def test_an_absent_max_tokens_is_capped_to_the_context_left():
    model = _WordModel()
    with LLMServer(model) as srv:
        assert call(srv, "POST", C, {"prompt": "w " * 18}).status == 200
        assert call(srv, "POST", C, {"prompt": "w " * 2}).status == 200
        assert_error(call(srv, "POST", C, {"prompt": "w " * 18, "max_tokens": 3}), 400, "max_tokens")
    assert model.asked == [2, 16]  # 20 - 18 left; else the default 16


# -- the queue and concurrency ------------------------------------------------------------------


def test_full_queue_is_503_with_retry_after_while_models_and_health_answer_at_once(local):
    with LLMServer(local, limits=Limits(queue_size=1)) as srv:
        long_answer: list[Answer] = []
        body = {"prompt": COUNTING, "max_tokens": 48, "temperature": 0}
        worker = threading.Thread(target=lambda: long_answer.append(call(srv, "POST", C, body)))
        worker.start()
        wait_until(lambda: srv.queue.admitted == 1)
        models, health = call(srv, "GET", "/v1/models"), call(srv, "GET", "/health")
        busy = call(srv, "POST", C, {"prompt": "Hi", "max_tokens": 1})
        still_running = worker.is_alive()
        worker.join(timeout=60)
    assert still_running, "the long generation ended before the probes: make it longer"
    assert models.status == 200 and models.body["data"][0]["id"] == local.model_id and models.seconds < 1.0
    assert health.status == 200 and health.body["queue"] == {"admitted": 1, "size": 1} and health.seconds < 1.0
    assert_error(busy, 503)
    assert int(busy.headers["retry-after"]) >= 1 and busy.seconds < 1.0
    assert long_answer[0].status == 200 and long_answer[0].body["usage"]["completion_tokens"] == 48


def test_bounded_concurrent_load_on_loopback(server):
    """20 short completions and 20 model lists, 4 at a time: each a 200 (or a 503 with
    Retry-After, retried), none an error, all within 60 s."""
    started = time.monotonic()

    def one(i: int) -> tuple[int, int]:
        for attempt in range(5):
            answer = call(server, "POST", C, {"prompt": f"Count: {i},", "max_tokens": 3, "temperature": 0}, timeout=60)
            if answer.status != 503:
                break
            time.sleep(float(answer.headers["retry-after"]))
        return answer.status, call(server, "GET", "/v1/models", timeout=10).status

    with ThreadPoolExecutor(max_workers=4) as pool:
        results = list(pool.map(one, range(20)))
    assert results == [(200, 200)] * 20
    assert time.monotonic() - started < 60


# -- slow clients, keys, binding ----------------------------------------------------------------


def test_a_slow_client_is_dropped_after_the_read_timeout(local):
    with LLMServer(local, limits=Limits(read_timeout=1.0)) as srv:
        started = time.monotonic()
        with socket.create_connection(("127.0.0.1", srv.port), timeout=5) as sock:
            sock.sendall(f"POST {C} HTTP/1.1\r\n".encode())
            closed = False
            for _ in range(20):  # a header byte every 0.2 s: each arrives well within any idle timeout
                try:
                    sock.sendall(b"X")
                    time.sleep(0.2)
                except OSError:
                    closed = True
                    break
            if not closed:
                sock.settimeout(2)
                closed = sock.recv(100) == b""
        assert closed and time.monotonic() - started < 3.5
        assert call(srv, "GET", "/health").status == 200


def test_an_api_key_is_required_once_set(local):
    with LLMServer(local, api_key="s3cret-key") as srv:
        missing = call(srv, "GET", "/v1/models")
        wrong = call(srv, "GET", "/v1/models", headers={"Authorization": "Bearer s3cret-kez"})
        assert_error(missing, 401)
        assert_error(wrong, 401)
        assert missing.headers["www-authenticate"] == "Bearer" and wrong.body["error"]["code"] == "invalid_api_key"
        assert_error(call(srv, "POST", C, {"prompt": "Hi"}, headers={"Authorization": "s3cret-key"}), 401)
        right = call(srv, "GET", "/v1/models", headers={"Authorization": "Bearer s3cret-key"})
        assert right.status == 200 and call(srv, "GET", "/health").status == 200
        assert OpenAIModel(srv.url, api_key="s3cret-key", retries=1).generate("Hi", max_tokens=2).completion_tokens <= 2
        with pytest.raises(TampError, match="HTTP 401"):
            OpenAIModel(srv.url, "smollm2", api_key="nope", retries=1).generate("Hi", max_tokens=2)


def test_no_key_means_no_bind_beyond_loopback(monkeypatch):
    started = time.monotonic()
    env = {k: v for k, v in os.environ.items() if k != "TAMP_LLM_API_KEY"}
    done = subprocess.run([sys.executable, "-m", "tamp.llm.server", "--host", "0.0.0.0", "--port", "0"],
                          capture_output=True, text=True, timeout=60, env=env)  # fmt: skip
    assert done.returncode == 2 and done.stdout == ""
    lines = done.stderr.strip().splitlines()
    assert len(lines) == 1 and "0.0.0.0" in lines[0]
    assert "--api-key" in lines[0] and "--allow-unauthenticated" in lines[0]
    assert time.monotonic() - started < 30  # refused before the model loads
    monkeypatch.delenv("TAMP_LLM_API_KEY", raising=False)
    with pytest.raises(SystemExit) as info:
        parse_args(["--host", "0.0.0.0", "--api-key", ""])
    assert info.value.code == 2
    monkeypatch.setenv("TAMP_LLM_API_KEY", "from-env")
    assert parse_args(["--host", "0.0.0.0"]).api_key == "from-env"  # a key: beyond loopback is allowed
    monkeypatch.delenv("TAMP_LLM_API_KEY")
    assert parse_args(["--host", "0.0.0.0", "--allow-unauthenticated"]).api_key is None
    with pytest.raises(ValueError, match="without an API key"):
        LLMServer(_WordModel(), "0.0.0.0")  # refused before binding
    assert is_loopback("127.0.0.1") and is_loopback("localhost") and is_loopback("::1")
    assert not is_loopback("0.0.0.0") and not is_loopback("") and not is_loopback("::")
