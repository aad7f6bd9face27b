"""The JSON manifest of a data or checkpoint folder, and the checkpoints it lists, read with
one clear error when they are missing or broken."""

from __future__ import annotations

import json
import subprocess
from pathlib import Path

from tamp.errors import TampError


def git_commit(where: str | Path | None = None) -> str | None:
    """The commit checked out at ``where`` (default: this package's folder), or None outside git."""
    where = Path(where) if where is not None else Path(__file__).resolve().parent
    try:
        out = subprocess.run(["git", "rev-parse", "HEAD"], cwd=where, capture_output=True, text=True, timeout=10)
    except (OSError, subprocess.SubprocessError):
        return None
    return out.stdout.strip() or None


def write_json(path: Path, data: dict) -> None:
    """``data`` as indented JSON at ``path``, atomically."""
    tmp = path.with_suffix(".tmp")
    tmp.write_text(json.dumps(data, indent=1))
    tmp.replace(path)  # a run stopped mid-write leaves the old manifest, not half a new one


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


def load_checkpoint(file: Path, key: str | None = None, name: str | None = None, manifest: str = "") -> dict:
    """The torch checkpoint ``file`` that ``manifest`` lists under ``name``; a :class:`TampError`
    when it does not load, or when its ``key`` entry (the model's own name) is not ``name``
    (no such check when ``key`` is None: a bare state dict)."""
    import pickle

    import torch  # here, not at module level: reading a manifest stays torch-free

    try:
        data = torch.load(file, map_location="cpu", weights_only=True)
    except pickle.UnpicklingError:  # torch's message is a paragraph about weights_only
        raise TampError(f"{file}: cannot load this checkpoint (not a torch weights file)") from None
    except (OSError, RuntimeError, EOFError) as err:
        raise TampError(f"{file}: cannot load this checkpoint ({err})") from None
    if key is not None and data.get(key) != name:
        raise TampError(f"{file}: holds {key} {data.get(key)}, {manifest} lists it as {name}")
    return data


__all__ = ["load_checkpoint", "read_manifest"]
