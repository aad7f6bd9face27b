"""Progress lines on stderr for long work (geometric verification, LLM calls, compare runs).

Library loops call :func:`tick`, which costs nothing unless a front end (the ``tamp``
command) has opened :func:`shown`; then a tqdm line on stderr counts the ticks and shows
the elapsed time, only when stderr is a terminal and only once the work has run for
``delay`` seconds, so short runs, pipes and logs stay clean. Python callers of :func:`tamp.plan` see no output.
"""

from __future__ import annotations

import itertools
import sys
import threading
import time
from contextlib import contextmanager
from dataclasses import dataclass, field
from typing import Any, Callable, Iterator, TextIO


@dataclass
class _Line:
    """One progress line: a label, a count, the latest detail and the elapsed time (tqdm)."""

    label: str
    total: int | None
    stream: TextIO
    delay: float
    start: float = field(default_factory=time.perf_counter)
    bar: Any = None
    lock: threading.Lock = field(default_factory=threading.Lock)
    pending: int = 0  # ticks before the line was drawn
    detail: str = ""

    def update(self, detail: str = "", advance: int = 0) -> None:
        with self.lock:
            self.pending += advance
            self.detail = detail or self.detail
            if self.bar is None:
                if time.perf_counter() - self.start < self.delay:
                    return
                from tqdm import tqdm  # loaded only when a line is actually drawn

                # The detail ("candidate 3, 4 steps") says what is counted; rates would mislead.
                shape = "{desc} {n_fmt}/{total_fmt} [{elapsed}<{remaining}]" if self.total else "{desc} [{elapsed}]"
                self.bar = tqdm(total=self.total, desc=self.label, file=self.stream, leave=False,
                                dynamic_ncols=True, bar_format=shape)  # fmt: skip
            if self.pending:
                self.bar.update(self.pending)
                self.pending = 0
            if self.detail:
                self.bar.set_description_str(f"{self.label}: {self.detail[:60]}", refresh=False)
            self.bar.refresh()

    def close(self) -> None:
        with self.lock:
            if self.bar is not None:
                self.bar.close()  # leave=False: the line is erased, the command's summary follows


_current: _Line | None = None


def tick(detail: str = "", advance: int = 1) -> None:
    """Count one unit of work (a verified candidate, an LLM call) on the open line, if any."""
    if _current is not None:
        _current.update(detail, advance)


@contextmanager
def shown(label: str, total: int | None = None, *, stream: TextIO | None = None, delay: float = 1.0,
          force: bool = False) -> Iterator[None]:
    """Show ticks made inside this block on ``stream`` (stderr) when it is a terminal.

    ``force`` draws on a non-terminal too (for tests). Nested blocks keep the outer line.
    """
    global _current
    stream = stream or sys.stderr
    if _current is not None or not (force or _isatty(stream)):
        yield
        return
    line = _current = _Line(label, total, stream, delay)
    stop = threading.Event()

    def refresh() -> None:  # redraws the elapsed time while one long step (a candidate) runs
        while not stop.wait(0.5):
            line.update()

    thread = threading.Thread(target=refresh, name="tamp-progress", daemon=True)
    thread.start()
    try:
        yield
    finally:
        _current = None
        stop.set()
        thread.join()
        line.close()


def numbered_lines(total: int, stream: TextIO | None = None) -> Callable[[str], None]:
    """A progress callback for logs and pipes: each call prints ``  [k/total] line`` on
    ``stream`` (stderr), where a terminal gets :func:`tick`'s line instead."""
    count = itertools.count(1)

    def say(line: str) -> None:
        print(f"  [{next(count)}/{total}] {line}", file=stream or sys.stderr, flush=True)

    return say


def _isatty(stream: TextIO) -> bool:
    try:
        return stream.isatty()
    except (AttributeError, ValueError):  # a closed or file-like stream without isatty
        return False
