"""Checkpoints listed in a manifest: loaded with one clear line when broken or mislabelled."""

from __future__ import annotations

import pytest
import torch

from tamp.errors import TampError
from tamp.manifests import load_checkpoint


def test_a_checkpoint_loads_when_it_holds_the_listed_model(tmp_path):
    file = tmp_path / "pick.pt"
    torch.save({"skill": "pick", "weights": torch.ones(2)}, file)
    data = load_checkpoint(file, "skill", "pick", "skills.json")
    assert data["skill"] == "pick" and torch.equal(data["weights"], torch.ones(2))
    with pytest.raises(TampError, match=r"pick\.pt: holds skill pick, skills\.json lists it as stack"):
        load_checkpoint(file, "skill", "stack", "skills.json")


@pytest.mark.parametrize("content", [b"garbage\n", b""])
def test_a_broken_checkpoint_is_one_line_naming_the_file(tmp_path, content):
    file = tmp_path / "on.pt"
    file.write_bytes(content)
    with pytest.raises(TampError, match=r"on\.pt: cannot load this checkpoint") as err:
        load_checkpoint(file, "predicate", "on", "predicates.json")
    assert "\n" not in str(err.value)


def test_a_missing_checkpoint_names_the_file(tmp_path):
    with pytest.raises(TampError, match=r"missing\.pt: cannot load this checkpoint"):
        load_checkpoint(tmp_path / "missing.pt", "skill", "pick", "skills.json")
