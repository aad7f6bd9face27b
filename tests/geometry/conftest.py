"""Shared geometry fixtures: the Panda model and the benchmark's TableEnv-like scene."""

from __future__ import annotations

from types import ModuleType

import pytest
from conftest import load_benchmark


@pytest.fixture(scope="session")
def panda_model():
    from tamp.geometry.robot import RobotModel

    return RobotModel.load()


@pytest.fixture(scope="session")
def collision_bench() -> ModuleType:
    return load_benchmark("geometry_collision")


@pytest.fixture(scope="session")
def table_scene(collision_bench):
    """Panda at the origin on a table (top at z = 0), a rack with legs, four 5 cm cubes."""
    return collision_bench.build_tableenv_like_scene()
