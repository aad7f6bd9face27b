"""Shared geometry fixtures: the Panda model and the benchmark's TableEnv-like scene."""

from __future__ import annotations

import importlib.util
from pathlib import Path
from types import ModuleType

import pytest

ROOT = Path(__file__).resolve().parents[2]


def collision_benchmark() -> ModuleType:
    """``benchmarks/geometry_collision.py`` as a module (the benchmarks folder is no package)."""
    path = ROOT / "benchmarks" / "geometry_collision.py"
    spec = importlib.util.spec_from_file_location("geometry_collision_benchmark", path)
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


@pytest.fixture(scope="session")
def panda_model():
    from tamp.geometry.robot import RobotModel

    return RobotModel.load()


@pytest.fixture(scope="session")
def collision_bench() -> ModuleType:
    return collision_benchmark()


@pytest.fixture(scope="session")
def table_scene(collision_bench):
    """Panda at the origin on a table (top at z = 0), a rack with legs, four 5 cm cubes."""
    return collision_bench.build_tableenv_like_scene()
