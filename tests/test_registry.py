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
