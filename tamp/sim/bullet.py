"""PyBullet, imported without the build-time banner its C module prints.

``import pybullet`` writes "pybullet build time: ..." to file descriptor 1 (3.2.5) or 2
(3.2.7), where it would mix into what the ``tamp`` command prints (a plan, a table, one-line
errors). Every module here imports PyBullet from this one, which silences both descriptors
for that first import only (a failed import still raises, once they are restored).
"""

from __future__ import annotations

import os
import sys


def _flush_c_stdio() -> None:
    try:
        import ctypes

        ctypes.CDLL(None).fflush(None)
    except (OSError, AttributeError):  # no C library to reach: the banner may show, nothing worse
        pass


def _import_quietly():
    if "pybullet" in sys.modules:
        return sys.modules["pybullet"]
    for stream in (sys.stdout, sys.stderr):
        try:
            stream.flush()
        except (AttributeError, OSError, ValueError):  # a closed or replaced stream
            pass
    saved = {fd: os.dup(fd) for fd in (1, 2)}  # C's stdout and stderr, whatever sys.stdout is now
    devnull = os.open(os.devnull, os.O_WRONLY)
    try:
        for fd in saved:
            os.dup2(devnull, fd)
        import pybullet

        _flush_c_stdio()  # into /dev/null: on a pipe, C's stdout buffer would print the banner at exit
    finally:
        for fd, copy in saved.items():
            os.dup2(copy, fd)
            os.close(copy)
        os.close(devnull)
    return pybullet


pybullet = _import_quietly()

__all__ = ["pybullet"]
