"""What keeps tamp's LLM server answering: limits, the bounded model queue, the bind check,
and a socket reader with a per-request deadline (stdlib only)."""

from __future__ import annotations

import io
import ipaddress
import math
import socket
import threading
import time
from contextlib import contextmanager
from dataclasses import dataclass
from typing import Iterator


@dataclass(frozen=True)
class Limits:
    """The server's limits; every one has a CLI option in ``python -m tamp.llm.server``."""

    max_body_bytes: int = 1 << 20  # 413 above; a valid 8192-token prompt is far smaller
    max_tokens: int = 1024  # the largest max_tokens accepted (400 above)
    max_prompts: int = 128  # prompts in one /v1/completions request
    queue_size: int = 8  # model requests admitted at once (running + waiting); 503 beyond
    max_connections: int = 64  # open connections; more are answered 503 and closed
    read_timeout: float = 10.0  # seconds to receive a whole request (headers and body)
    write_timeout: float = 30.0  # seconds per send of the answer to a slow reader


class QueueFull(Exception):
    def __init__(self, retry_after: int) -> None:
        super().__init__(f"the model queue is full; retry after {retry_after} s")
        self.retry_after = retry_after


class ModelQueue:
    """At most ``size`` model requests admitted (one runs, the others wait in order for the
    model lock); a request beyond that gets :class:`QueueFull` at once, not a wait."""

    def __init__(self, size: int) -> None:
        if size < 1:
            raise ValueError("the queue size must be at least 1")
        self.size = size
        self._admitted = 0
        self._count_lock = threading.Lock()
        self._model_lock = threading.Lock()  # one model call at a time: the backend is not reentrant
        self._mean_seconds = 1.0  # running mean of a model request's time, for Retry-After

    @property
    def admitted(self) -> int:
        return self._admitted

    @contextmanager
    def slot(self) -> Iterator[None]:
        with self._count_lock:
            if self._admitted >= self.size:
                raise QueueFull(max(1, min(60, math.ceil(self._mean_seconds * self._admitted))))
            self._admitted += 1
        try:
            with self._model_lock:
                started = time.perf_counter()
                try:
                    yield
                finally:
                    self._mean_seconds = 0.8 * self._mean_seconds + 0.2 * (time.perf_counter() - started)
        finally:
            with self._count_lock:
                self._admitted -= 1


def is_loopback(host: str) -> bool:
    """Whether every address ``host`` names is a loopback one ("" and 0.0.0.0 are not)."""
    if host in ("", "0.0.0.0", "::"):
        return False
    try:
        return ipaddress.ip_address(host).is_loopback
    except ValueError:
        pass
    try:
        infos = socket.getaddrinfo(host, None)
    except OSError:
        return False
    return bool(infos) and all(ipaddress.ip_address(info[4][0]).is_loopback for info in infos)


class DeadlineReader(io.RawIOBase):
    """The socket's reads, each with a timeout of what is left of the request's deadline:
    a client trickling bytes (slowloris) cannot hold a handler past ``read_timeout``."""

    def __init__(self, sock: socket.socket, timeout: float) -> None:
        super().__init__()
        self.sock, self.timeout = sock, timeout
        self.deadline = time.monotonic() + timeout

    def restart(self) -> None:
        self.deadline = time.monotonic() + self.timeout

    def readable(self) -> bool:
        return True

    def readinto(self, buffer) -> int:
        left = self.deadline - time.monotonic()
        if left <= 0:
            raise TimeoutError("the request took longer than the read timeout")
        self.sock.settimeout(left)
        return self.sock.recv_into(buffer)
