"""Session fixtures: predicate data of one blocks tower3 scene set per split, a checkpoint trained on it a few steps."""

from __future__ import annotations

import io
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[3]
BLOCKS = ROOT / "domains" / "blocks"
TABLEENV = ROOT / "domains" / "tableenv"


@pytest.fixture(scope="session")
def tiny_data(tmp_path_factory) -> tuple[Path, dict, str]:
    """(folder, manifest, the stderr log) of the data of tower3 with one training and one held-out seed."""
    import torch

    from tamp.learned.predicates.data import build

    torch.set_num_threads(1)
    out = tmp_path_factory.mktemp("predicate-data")
    log = io.StringIO()
    manifest = build([BLOCKS], out, [1000], [5000], problems="tower3", command="test", log=log)
    return out, manifest, log.getvalue()


@pytest.fixture(scope="session")
def tiny_checkpoint(tiny_data, tmp_path_factory):
    """(folder, report) of a checkpoint trained for a few steps on ``tiny_data``."""
    from tamp.learned.predicates.train import train_predicates

    out = tmp_path_factory.mktemp("predicates")
    report = train_predicates([BLOCKS], tiny_data[0], out, steps=5, seed=0, threads=1, command="test")
    return out, report
