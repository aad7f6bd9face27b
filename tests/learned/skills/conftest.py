"""Demonstrations recorded once per session: two blocks tower3 episodes (training seeds), with point clouds."""

from __future__ import annotations

import io
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[3]
BLOCKS = ROOT / "domains" / "blocks"


@pytest.fixture(scope="session")
def demos(tmp_path_factory) -> tuple[Path, dict, str]:
    """(folder, manifest, the stderr log) of two recorded episodes."""
    import torch

    from tamp.learned.skills.demos import record

    torch.set_num_threads(1)
    out = tmp_path_factory.mktemp("demos")
    log = io.StringIO()
    manifest = record(BLOCKS, 2, out, seed=1000, point_cloud=True, problems="tower3", command="test", log=log)
    return out, manifest, log.getvalue()
