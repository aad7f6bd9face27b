"""The JSON manifest of a data or checkpoint folder, read with one clear error when it is missing or broken."""

from __future__ import annotations

import json
from pathlib import Path

from tamp.errors import TampError


def read_manifest(path: str | Path, missing: str, kind: str) -> dict:
    """``path``'s JSON; a :class:`TampError` ``PATH: {missing}`` when there is no such file, and
    ``PATH: not a {kind} (why)`` when it does not parse."""
    path = Path(path)
    if not path.is_file():
        raise TampError(f"{path}: {missing}")
    try:
        return json.loads(path.read_text())
    except json.JSONDecodeError as err:
        raise TampError(f"{path}: not a {kind} ({err})") from None


__all__ = ["read_manifest"]
