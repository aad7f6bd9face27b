"""The learned feasibility model: features, data generation, training, AUC, save/load, CLI."""

from __future__ import annotations

import json
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

import tamp
from tamp.learned.feasibility.features import feature_names, featurize
from tamp.learned.feasibility.train import roc_auc

ROOT = Path(__file__).resolve().parents[3]
TABLEENV = ROOT / "domains" / "tableenv"


@pytest.fixture(scope="module")
def task4():
    domain = tamp.load_domain(str(TABLEENV / "domain.pddl"))
    return tamp.load_problem(str(TABLEENV / "problems" / "task4-out-of-reach.pddl"), domain, seed=1)


@pytest.fixture(scope="module")
def dataset():
    from tamp.learned.feasibility.data import generate

    return generate(TABLEENV, samples=300, seed=0)


@pytest.fixture(scope="module")
def trained(dataset):
    from tamp.learned.feasibility.train import train

    return train(dataset, epochs=200, seed=0)


def test_feature_shapes(task4):
    from skills.grasping import grasp_candidates
    from tamp.geometry.transforms import Pose

    scene = task4.initial_scene
    rng = np.random.default_rng(0)
    grasp = {"grasp": grasp_candidates(scene.body("red"), rng, 2)[0]}
    x = featurize(scene, "pick", ("red",), grasp)
    assert x.dtype == np.float32 and x.shape == (len(feature_names("pick", 1, grasp)),)
    place = {"pose": Pose((0.5, 0.1, 0.03))}
    y = featurize(scene, "place", ("red", "table"), place)
    assert y.shape == (len(feature_names("place", 2, place)),)
    goal = {"box_goal": np.array([0.5, 0.0])}
    z = featurize(scene, "pull", ("red", "hook"), goal)
    assert z.shape == (len(feature_names("pull", 2, goal)),)
    assert np.all(np.isfinite(x)) and np.all(np.isfinite(y)) and np.all(np.isfinite(z))
    # relative to the robot base: red is in front of the robot, at its position along x
    names = feature_names("pick", 1, grasp)
    assert x[names.index("arg0.x")] == pytest.approx(scene.position("red")[0], abs=1e-6)
    assert x[names.index("hand_empty")] == 1.0


def test_auc_hand_made():
    assert roc_auc([0, 0, 1, 1], [0.1, 0.2, 0.8, 0.9]) == 1.0
    assert roc_auc([0, 0, 1, 1], [0.9, 0.8, 0.2, 0.1]) == 0.0
    assert roc_auc([0, 1, 0, 1], [0.5, 0.5, 0.5, 0.5]) == 0.5
    assert roc_auc([0, 0, 1, 1], [0.1, 0.4, 0.35, 0.8]) == 0.75
    assert roc_auc([0, 1, 1], [0.3, 0.3, 0.9]) == 0.75  # one tie counts half
    assert roc_auc([1, 1], [0.2, 0.3]) is None


def test_data_labels_both_classes(dataset):
    assert len(dataset.examples) == 300
    labels = {e.label for e in dataset.examples}
    assert labels == {0, 1}
    pos, neg = dataset.counts()["pick"]
    assert pos > 0 and neg > 0  # boxes out of reach fail, the hook and boxes in reach succeed
    x, y, _ = dataset.arrays("pick")
    assert x.shape == (pos + neg, len(feature_names("pick", 1, dataset.params["pick"])))


def test_training_beats_chance(trained):
    from tamp.learned.feasibility.data import generate

    model, metrics = trained
    for m in metrics.values():
        assert m["examples"] > 0 and 0.0 <= m.get("accuracy", 0.0) <= 1.0
    # held-out scenes of another seed: the models rank feasible checks above infeasible ones
    unseen = generate(TABLEENV, samples=200, seed=1)
    for skill, least in (("pick", 0.7), ("place", 0.6)):
        x, y, _ = unseen.arrays(skill)
        assert 0 < y.sum() < len(y)
        assert roc_auc(y, model.skills[skill].probabilities(x)) > least, skill


def test_save_load_predict(trained, task4, tmp_path):
    from tamp.learned.feasibility import FeasibilityModel, affordance

    model, _ = trained
    model.save(tmp_path)
    meta = json.loads((tmp_path / "feasibility.json").read_text())
    assert set(meta["skills"]) == set(model.skills)
    loaded = FeasibilityModel.load(tmp_path)
    scene = task4.initial_scene
    for skill, args in [("pick", ("red",)), ("pick", ("hook",)), ("place", ("hook", "table")), ("pull", ("red", "hook"))]:
        p = loaded.predict(scene, skill, args)
        assert 0.0 <= p <= 1.0
        assert p == pytest.approx(model.predict(scene, skill, args), abs=1e-6)
    params = loaded.sample_params(scene, "pick", ("hook",))[0]
    assert 0.0 <= loaded.predict(scene, "pick", ("hook",), params) <= 1.0
    score = affordance(tmp_path)
    assert 0.0 <= score(scene, "pick", ["hook"]) <= 1.0
    assert score(task4, scene, tamp.Step("pick", ("hook",))) == pytest.approx(score(scene, "pick", ("hook",)))
    assert score(scene, "wipe", ("red",)) == 1.0  # no model for the skill: no evidence against it
    with pytest.raises(tamp.TampError):
        loaded.predict(scene, "wipe", ("red",))


def test_cli(tmp_path):
    out = tmp_path / "model"
    cmd = [sys.executable, "-m", "tamp.learned.feasibility.cli", str(TABLEENV), "--samples", "40", "--epochs", "30", "--out", str(out)]
    done = subprocess.run(cmd, capture_output=True, text=True, timeout=120)
    assert done.returncode == 0, done.stderr
    assert "accuracy" in done.stdout and "40/40 checks" in done.stderr
    assert (out / "feasibility.json").is_file() and list(out.glob("*.pt"))
    bad = subprocess.run([sys.executable, "-m", "tamp.learned.feasibility.cli", str(tmp_path / "nope")], capture_output=True, text=True)
    assert bad.returncode == 2 and "Traceback" not in bad.stderr


def test_load_broken_model(trained, tmp_path):
    """A missing manifest, a garbage checkpoint, or weights of another shape: one TampError naming the file."""
    from tamp.learned.feasibility import FeasibilityModel

    with pytest.raises(tamp.TampError, match="feasibility.json: no such file"):
        FeasibilityModel.load(tmp_path / "none")
    model, _ = trained
    model.save(tmp_path / "ok")
    meta = json.loads((tmp_path / "ok" / "feasibility.json").read_text())
    skill = sorted(meta["skills"])[0]
    file = tmp_path / "ok" / meta["skills"][skill]["checkpoint"]
    good = file.read_bytes()
    file.write_bytes(b"not weights")
    with pytest.raises(tamp.TampError, match="not a torch weights file") as err:
        FeasibilityModel.load(tmp_path / "ok")
    assert str(file) in str(err.value)
    file.write_bytes(good)
    meta["skills"][skill]["features"] = meta["skills"][skill]["features"][:-1]  # one input fewer than the weights
    (tmp_path / "ok" / "feasibility.json").write_text(json.dumps(meta))
    with pytest.raises(tamp.TampError, match=f"does not match skill '{skill}'") as err:
        FeasibilityModel.load(tmp_path / "ok")
    assert "\n" not in str(err.value)
    del meta["skills"][skill]["mean"]
    (tmp_path / "ok" / "feasibility.json").write_text(json.dumps(meta))
    with pytest.raises(tamp.TampError, match="has no valid 'mean' entry"):
        FeasibilityModel.load(tmp_path / "ok")
    del meta["skills"]
    (tmp_path / "ok" / "feasibility.json").write_text(json.dumps(meta))
    with pytest.raises(tamp.TampError, match="feasibility.json: lists no skills"):  # not an empty model
        FeasibilityModel.load(tmp_path / "ok")
