"""Training for a few steps, checkpoints and their mismatches, the CLI."""

from __future__ import annotations

import json
import shutil

import pytest
import torch
from tamp.errors import TampError

from tests.learned.predicates.conftest import BLOCKS


def test_a_few_steps_train_and_the_checkpoint_loads(tiny_checkpoint):
    from tamp.learned.predicates.model import LearnedPredicates

    out, report = tiny_checkpoint
    assert set(report.metrics) == {"on", "inhand"}
    for m in report.metrics.values():
        assert m.held_out > 0 and sum(map(sum, m.confusion)) == m.held_out
    learned = LearnedPredicates.load(out)
    assert learned.model("on", 2).arity == 2 and learned.model("inhand", 1).arity == 1
    record = json.loads((out / "training.json").read_text())
    assert record["train_seeds"] == [1000] and record["held_out_seeds"] == [5000]
    assert set(record["metrics"]) == {"on", "inhand"} and record["command"] == "test" and record["date"]
    assert report.bytes < 1_000_000


def test_a_mismatched_checkpoint_is_a_clear_error(tiny_checkpoint, tmp_path):
    from tamp.learned.predicates.model import METADATA, LearnedPredicates, PointNet

    out, _ = tiny_checkpoint
    with pytest.raises(TampError, match="no learned classifier for predicate under"):
        LearnedPredicates.load(out).model("under")
    with pytest.raises(TampError, match="trained with 2 arguments, the domain's takes 1"):
        LearnedPredicates.load(out).model("on", 1)

    wrong = tmp_path / "wrong-predicate"
    shutil.copytree(out, wrong)
    meta = json.loads((wrong / METADATA).read_text())
    meta["predicates"]["on"]["checkpoint"] = "inhand.pt"
    (wrong / METADATA).write_text(json.dumps(meta))
    with pytest.raises(TampError, match="holds predicate inhand"):
        LearnedPredicates.load(wrong)

    size = tmp_path / "wrong-input-size"
    shutil.copytree(out, size)
    data = torch.load(size / "on.pt", weights_only=True)
    data["layout"] = {**data["layout"], "points": 128}
    torch.save(data, size / "on.pt")
    with pytest.raises(TampError, match="on.pt: input layout differs: points 128, this version's 224"):
        LearnedPredicates.load(size)

    widths = tmp_path / "wrong-widths"
    shutil.copytree(out, widths)
    data = torch.load(widths / "on.pt", weights_only=True)
    data["state"] = PointNet(widths=(16, 32, 64)).state_dict()
    torch.save(data, widths / "on.pt")
    with pytest.raises(TampError, match="weights do not fit predicate on"):
        LearnedPredicates.load(widths)

    model = LearnedPredicates.load(out).model("on")
    with pytest.raises(TampError, match="input of shape"):
        model.probability(torch.zeros(1, 100, 3).numpy(), torch.zeros(1, 100, dtype=torch.int8).numpy())


def test_cli_reports_a_missing_checkpoint_in_one_line(tmp_path, capsys):
    from tamp.learned.predicates.cli import main

    code = main(["train-predicates", str(BLOCKS), "--evaluate", "--out", str(tmp_path / "none"),
                 "--data", str(tmp_path / "data")])  # fmt: skip
    err = capsys.readouterr().err.strip()
    assert code == 2 and len(err.splitlines()) == 1 and "no learned predicates here" in err
    assert main(["train-predicates", str(BLOCKS), "--steps", "0"]) == 2
    assert "--steps must be positive" in capsys.readouterr().err


def test_cli_evaluates_a_checkpoint(tiny_data, tiny_checkpoint, capsys):
    from tamp.learned.predicates.cli import main

    code = main(["train-predicates", str(BLOCKS), "--evaluate", "--out", str(tiny_checkpoint[0]),
                 "--data", str(tiny_data[0]), "--seeds", "1", "--held-out", "1", "--problems", "tower3",
                 "--resume"])  # fmt: skip
    out = capsys.readouterr().out
    assert code == 0 and "accuracy" in out and "inhand" in out
