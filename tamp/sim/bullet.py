"""PyBullet, imported without the build-time banner its C module prints on stdout.

``import pybullet`` writes "pybullet build time: ..." to file descriptor 1, where it would
mix into what the ``tamp`` command prints there (a plan, a table). Every module here imports
PyBullet from this one, which silences descriptor 1 for that first import only.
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
    try:
        sys.stdout.flush()
    except (AttributeError, OSError, ValueError):  # a closed or replaced stdout
        pass
    fd = 1  # C's stdout, whatever sys.stdout is now (a progress display may have replaced it)
    saved = os.dup(fd)
    devnull = os.open(os.devnull, os.O_WRONLY)
    try:
        os.dup2(devnull, fd)
        import pybullet

        _flush_c_stdio()  # into /dev/null: on a pipe, C's stdout buffer would print the banner at exit
    finally:
        os.dup2(saved, fd)
        os.close(saved)
        os.close(devnull)
    return pybullet


pybullet = _import_quietly()

__all__ = ["pybullet"]
