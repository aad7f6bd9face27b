"""Training on tiny real demos: a few epochs run, checkpoints round-trip, mismatches are clear errors."""

from __future__ import annotations

import json

import numpy as np
import pytest
import torch

from tamp.errors import TampError
from tamp.learned.skills.model import METADATA, LearnedSkills, feature_size
from tamp.learned.skills.train import evaluate_checkpoint, load_demos, skill_data, train_skills

from .conftest import BLOCKS

torch.set_num_threads(1)


@pytest.fixture(scope="module")
def trained(demos, tmp_path_factory):
    out = tmp_path_factory.mktemp("skills")
    report = train_skills(BLOCKS, demos[0], epochs=3, out=out, seed=0, command="test")
    return out, report


def test_training_runs_and_reports_held_out_metrics(trained, demos):
    out, report = trained
    assert set(report.metrics) == {"pick", "stack"}
    meta = json.loads((out / METADATA).read_text())
    assert meta["train_seeds"] == [1000] and meta["held_out_seeds"] == [1001]
    for m in report.metrics.values():
        assert m.train_ticks > 0 and m.held_out_ticks > 0 and np.isfinite(m.policy_loss)
        assert 0.0 <= m.termination_accuracy <= 1.0 and 0.0 <= m.false_early_rate <= 1.0
        assert m.runs == 2  # tower3: two picks and two stacks in the held-out episode
    assert report.bytes < 400_000  # small checkpoints


def test_checkpoint_round_trips(trained, demos):
    out, report = trained
    learned = LearnedSkills.load(out, input_size=feature_size(2))
    _, _, held = load_demos(demos[0])
    data = skill_data(held, ["pick", "stack"])["pick"]
    model = learned.skill("pick")
    target = model.target(data.x[:5], data.q[:5])
    assert target.shape == (5, 7) and model.ended(data.x[:5]).shape == (5,)
    again = evaluate_checkpoint(out, demos[0])
    assert again["pick"].joint_rmse == pytest.approx(report.metrics["pick"].joint_rmse, rel=1e-5)
    with pytest.raises(TampError, match="no learned model for skill push"):
        learned.skill("push")


def test_mismatched_checkpoints_are_clear_errors(trained, tmp_path, demos, capsys):
    out, _ = trained
    with pytest.raises(TampError, match=r"pick\.pt: skill pick takes observations of size 32, expected 40"):
        LearnedSkills.load(out, input_size=feature_size(3))
    # A checkpoint file that holds another skill than the manifest says.
    bad = tmp_path / "bad"
    bad.mkdir()
    meta = json.loads((out / METADATA).read_text())
    for name in ("pick", "stack"):
        (bad / f"{name}.pt").write_bytes((out / f"{name}.pt").read_bytes())
    meta["skills"]["pick"]["checkpoint"] = "stack.pt"
    (bad / METADATA).write_text(json.dumps(meta))
    with pytest.raises(TampError, match=r"stack\.pt: holds skill stack, skills\.json lists it as pick"):
        LearnedSkills.load(bad)
    # Through the CLI: exit 2 with the file named.
    meta = json.loads((out / METADATA).read_text())
    meta["skills"]["stack"]["input_size"] = 31
    (bad / METADATA).write_text(json.dumps(meta))
    (bad / "pick.pt").write_bytes((out / "pick.pt").read_bytes())
    from tamp.cli import main

    assert main(["train-skills", str(BLOCKS), "--demos", str(demos[0]), "--out", str(bad), "--evaluate"]) == 2
    assert "stack.pt: skill stack takes observations of size 31, expected 32" in capsys.readouterr().err
