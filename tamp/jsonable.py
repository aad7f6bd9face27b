"""Any value as plain JSON types: what the plan JSON writer and the replay data share."""

from __future__ import annotations

import dataclasses
import enum
import math
import os
from typing import Any, Mapping


def to_json(value: Any) -> Any:
    """``value`` as JSON types: arrays and numpy scalars, poses, dataclasses, paths, enums, sets.

    Non-finite floats become the strings ``"NaN"``, ``"Infinity"`` and ``"-Infinity"``
    (strict JSON has no such numbers); anything else unknown becomes its ``str``.
    """
    if value is None or isinstance(value, (bool, str)):
        return value
    if isinstance(value, int):
        return int(value)
    if isinstance(value, float):
        return _number(value)
    if hasattr(value, "tolist") and callable(value.tolist):  # numpy arrays and scalars
        return to_json(value.tolist())
    if hasattr(value, "to_list") and callable(value.to_list):  # Pose: x y z qx qy qz qw
        return to_json(value.to_list())
    if dataclasses.is_dataclass(value) and not isinstance(value, type):
        return {f.name: to_json(getattr(value, f.name)) for f in dataclasses.fields(value)}
    if isinstance(value, Mapping):
        return {str(k): to_json(v) for k, v in value.items()}
    if isinstance(value, (set, frozenset)):
        return sorted((to_json(v) for v in value), key=repr)  # sets have no order: make the file stable
    if isinstance(value, (list, tuple)):
        return [to_json(v) for v in value]
    if isinstance(value, os.PathLike):
        return os.fspath(value)
    if isinstance(value, enum.Enum):
        return to_json(value.value)
    if isinstance(value, bytes):
        return value.hex()
    return str(value)


def _number(value: float) -> float | str:
    if math.isfinite(value):
        return value
    return "NaN" if math.isnan(value) else ("Infinity" if value > 0 else "-Infinity")
