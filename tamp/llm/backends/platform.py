"""What a language model's numbers depend on besides the seed: library versions, the CPU, the precision.

The embedded model's option scores are deterministic on one machine, but not across
machines: the CPU's instruction set picks the matrix kernels (and whether ``dtype="auto"``
means bfloat16), and those change the last bits of a log-probability. Where two options are
nearly tied, that flips a choice. Measured 2026-12-20: the blocks suite under the same
commit, on an AMD EPYC with AVX512-BF16, differs from the earlier figures in docs/experiments.md (taken on
a machine without native bfloat16, so in float32) in 1 to 4 of 49 rows per LLM planner in
bfloat16, and in all but one of those in float32. Benchmarks therefore print and save this
description beside their figures.
"""

from __future__ import annotations

import platform
from importlib import metadata
from pathlib import Path

LIBRARIES = ("torch", "transformers", "peft", "tokenizers", "gguf")


def versions(names: tuple[str, ...] = LIBRARIES) -> dict[str, str]:
    """Installed versions of ``names`` (those not installed are left out)."""
    out = {}
    for name in names:
        try:
            out[name] = metadata.version(name)
        except metadata.PackageNotFoundError:
            pass
    return out


def cpu_name() -> str:
    """The CPU's model name (Linux: /proc/cpuinfo), else what :mod:`platform` says."""
    try:
        for line in Path("/proc/cpuinfo").read_text().splitlines():
            if line.lower().startswith("model name"):
                return line.split(":", 1)[1].strip()
    except OSError:
        pass
    return platform.processor() or platform.machine()


def describe() -> dict:
    """Library versions, CPU, native bfloat16 and the local backend's resolved precision."""
    from tamp.llm.backends.local import native_bfloat16, resolve_dtype

    return {"versions": versions(), "cpu": cpu_name(), "native_bfloat16": native_bfloat16(), "dtype": resolve_dtype()}


def summary(info: dict) -> str:
    """One line for a benchmark's output."""
    native = ", ".join(info["native_bfloat16"]) or "none"
    libs = ", ".join(f"{k} {v}" for k, v in info["versions"].items())
    return f"local model precision {info['dtype']} (CPU {info['cpu']}; native bfloat16: {native}); {libs}"
