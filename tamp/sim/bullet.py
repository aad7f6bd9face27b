"""PyBullet, imported without the build-time banner its C module prints on stdout.

``import pybullet`` writes "pybullet build time: ..." to file descriptor 1, where it would
mix into what the ``tamp`` command prints there (a plan, a table). Every module here imports
PyBullet from this one, which silences descriptor 1 for that first import only.
"""

from __future__ import annotations

import os
import sys


def _import_quietly():
    if "pybullet" in sys.modules:
        return sys.modules["pybullet"]
    try:
        sys.stdout.flush()
        fd = sys.stdout.fileno()
    except (AttributeError, OSError, ValueError):  # a captured or replaced stdout has no descriptor
        fd = 1
    saved = os.dup(fd)
    devnull = os.open(os.devnull, os.O_WRONLY)
    try:
        os.dup2(devnull, fd)
        import pybullet
    finally:
        os.dup2(saved, fd)
        os.close(saved)
        os.close(devnull)
    return pybullet


pybullet = _import_quietly()

__all__ = ["pybullet"]
