"""Registries: lazily registered names are listed, loaded on first use, and fail cleanly."""

from __future__ import annotations

import pytest

from tamp import TampError
from tamp.registry import Registry


def test_lazy_name_is_listed_and_loaded_on_first_get(tmp_path, monkeypatch):
    registry: Registry[object] = Registry("codec")
    (tmp_path / "tamp_lazy_codec_test.py").write_text(
        "from tests_registry_target import REGISTRY\nREGISTRY.register('zip')(len)\n"
    )
    (tmp_path / "tests_registry_target.py").write_text("REGISTRY = None\n")
    monkeypatch.syspath_prepend(str(tmp_path))
    import tests_registry_target

    tests_registry_target.REGISTRY = registry
    registry.register_lazy("Zip", "tamp_lazy_codec_test")
    assert registry.names() == ["zip"] and "ZIP" in registry
    assert registry.get("zip") is len  # importing the module registered it


def test_a_lazy_module_that_does_not_register_the_name_forgets_it():
    registry: Registry[object] = Registry("codec")
    registry.register_lazy("json", "json")
    with pytest.raises(TampError, match=r"unknown codec 'json'; codecs: none"):
        registry.get("json")
    assert registry.names() == []


def test_unknown_name_suggests_close_ones():
    registry: Registry[int] = Registry("planner")
    registry.register("astar")(1)
    registry.register_lazy("saycan", "json")
    with pytest.raises(TampError) as info:
        registry.get("saycam")
    assert str(info.value) == "tamp: error: unknown planner 'saycam' (did you mean 'saycan'?); planners: astar, saycan"


def test_a_lazy_module_that_cannot_import_is_an_input_error():
    registry: Registry[object] = Registry("planner")
    registry.register_lazy("ghost", "tamp_no_such_module")
    with pytest.raises(TampError, match="planner 'ghost' is unavailable: cannot import tamp_no_such_module"):
        registry.get("ghost")


def test_overridden_swaps_entries_for_a_block_and_restores_them():
    from tamp.registry import Registry

    reg: Registry[int] = Registry("thing")
    reg.register("a")(1)
    with reg.overridden({"A": 10, "b": 20}):
        assert reg.get("a") == 10 and reg.get("b") == 20
    assert reg.get("a") == 1 and "b" not in reg
    try:
        with reg.overridden({"a": 5}):
            raise RuntimeError
    except RuntimeError:
        pass
    assert reg.get("a") == 1


def test_tamp_plugins_adds_a_planner_from_a_file_without_packaging(tmp_path):
    """``TAMP_PLUGINS=FILE.py``: the file is imported before a registry misses a name, so the
    planner it registers plans from the CLI; an entry that fails to import is one line, exit 2."""
    import os
    import subprocess
    import sys

    from conftest import ROOT

    plugin = tmp_path / "my_planner.py"
    plugin.write_text("from tamp.planning import bfs_planner, register_planner\n\n"
                      "@register_planner('shortest')\n"
                      "def shortest(problem, **options):\n"
                      "    return bfs_planner(problem, **options)\n")  # fmt: skip
    blocks = ROOT / "domains" / "blocks"
    command = [sys.executable, "-m", "tamp.cli", "plan", blocks / "domain.pddl", blocks / "problems" / "stack3.pddl",
               "--planner", "shortest"]  # fmt: skip
    for entry, code, text in ((str(plugin), 0, "(unstack blue red)"), ("no_such_plugin_module", 2, "TAMP_PLUGINS: "
                              "cannot import no_such_plugin_module: ModuleNotFoundError")):  # fmt: skip
        out = subprocess.run(command, capture_output=True, text=True, env={**os.environ, "TAMP_PLUGINS": entry})
        assert out.returncode == code and text in out.stdout + out.stderr, out.stderr
        assert "Traceback" not in out.stderr
