"""tamp.llm.backends.platform: what the embedded model's scores depend on, as benchmarks record it."""

from importlib import metadata

from tamp.llm.backends import platform
from tamp.llm.backends.local import resolve_dtype


def test_describe_names_the_installed_libraries_cpu_and_resolved_precision(monkeypatch):
    monkeypatch.setenv("TAMP_LLM_DTYPE", "float32")
    info = platform.describe()
    assert info["versions"]["torch"] == metadata.version("torch")
    assert info["versions"]["transformers"] == metadata.version("transformers")
    assert info["dtype"] == "float32" == resolve_dtype()
    assert info["cpu"] and isinstance(info["native_bfloat16"], list)
    line = platform.summary(info)
    assert line.startswith("local model precision float32 (CPU ") and f"torch {metadata.version('torch')}" in line


def test_versions_leaves_out_what_is_not_installed():
    assert platform.versions(("torch", "no-such-package-xyz")) == {"torch": metadata.version("torch")}
