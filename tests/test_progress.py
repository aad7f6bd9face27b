"""tamp.progress: a line on a terminal's stderr for long work, nothing otherwise."""

from __future__ import annotations

import io
import time

from tamp import progress


class _Terminal(io.StringIO):
    def isatty(self) -> bool:
        return True


def test_ticks_draw_a_line_on_a_terminal_and_erase_it():
    stream = _Terminal()
    with progress.shown("verifying", stream=stream, delay=0.0):
        for i in range(3):
            progress.tick(f"candidate {i + 1}")
    text = stream.getvalue()
    assert "verifying: candidate 3" in text
    assert text.endswith("\r")  # erased at the end, so the command's summary line follows cleanly


def test_a_long_step_without_ticks_still_shows_elapsed_time():
    stream = _Terminal()
    with progress.shown("planning", stream=stream, delay=0.1):
        time.sleep(0.8)  # one long candidate: the refresher draws the line anyway
    assert "planning [00:00]" in stream.getvalue()


def test_silent_on_a_pipe_for_short_work_and_outside_shown():
    pipe = io.StringIO()
    with progress.shown("verifying", stream=pipe, delay=0.0):
        progress.tick("candidate 1")
    assert pipe.getvalue() == ""
    quick = _Terminal()
    with progress.shown("verifying", stream=quick, delay=5.0):
        progress.tick("candidate 1")
    assert quick.getvalue() == ""
    progress.tick("no line open")  # a library caller: a no-op
