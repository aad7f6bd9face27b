"""Demonstrations: real planning and PyBullet physics on blocks tower3."""

from __future__ import annotations

import io
import json

import numpy as np
import pytest

from tamp.errors import TampError
from tamp.learned.skills.demos import ARRAYS, MANIFEST, load_episode, record

from .conftest import BLOCKS


def test_episodes_have_consistent_shapes_and_labels(demos):
    out, manifest, log = demos
    assert [e["seed"] for e in manifest["episodes"]] == [1000, 1001]
    assert manifest["skills"] == ["pick", "stack"] and manifest["max_arguments"] == 2
    assert set(manifest["arrays"]) == set(ARRAYS)
    assert "demos: episode 2/2 seed 1001 tower3: ok" in log
    for entry in manifest["episodes"]:
        assert entry["success"] and len(entry["plan"]) == 4
        e = load_episode(out, entry)
        t, s = len(e["q"]), len(e["step_skill"])
        assert t == entry["ticks"] > 100 and s == 4
        for name in ("q", "target", "q_next"):
            assert e[name].shape == (t, 7)
        assert e["fingers"].shape == (t, 2) and e["tcp"].shape == (t, 7)
        assert e["objects"].shape == (t, 2, 7) and e["objects_mask"].shape == (t, 2)
        for name in ("time", "skill", "step", "segment", "phase", "segment_end", "skill_end"):
            assert e[name].shape == (t,)
        # One skill end per step, on the step's last tick; every skill end ends a segment too.
        assert e["skill_end"].sum() == s
        ends = np.flatnonzero(e["skill_end"])
        assert ends[-1] == t - 1
        assert np.all(e["step"][ends] == np.arange(s)) and np.all(e["step"][ends[:-1] + 1] == np.arange(1, s))
        assert np.all(e["segment_end"][ends] == 1) and e["segment_end"].sum() > s
        # Ticks are consecutive: a tick starts where the last one ended.
        assert np.allclose(e["q"][1:], e["q_next"][:-1])
        assert np.all(np.diff(e["time"]) > 0)
        # pick has one argument body, stack two; the quaternions are unit.
        picks = e["skill"] == manifest["skills"].index("pick")
        assert np.all(e["objects_mask"][picks] == [1, 0]) and np.all(e["objects_mask"][~picks] == 1)
        assert np.allclose(np.linalg.norm(e["objects"][..., 3:], axis=-1)[e["objects_mask"] == 1], 1.0, atol=1e-5)
        assert e["pc_points"].shape == (s, 2, 2, 512, 3) and e["pc_valid"].shape == (s, 2, 2)
        assert int(e["success"]) == 1


def test_point_clouds_lie_on_the_objects(demos):
    import tamp

    out, manifest, _ = demos
    entry = manifest["episodes"][0]
    e = load_episode(out, entry)
    domain = tamp.load_domain(str(BLOCKS / "domain.pddl"))
    scene = tamp.load_problem(str(BLOCKS / "problems" / "tower3.pddl"), domain, seed=entry["seed"]).initial_scene
    first = e["step_args"][0][0]
    assert e["pc_valid"][0, 0, 0] == 1
    centre = np.asarray(scene.body(first).pose.position)
    # Within the 5 cm cube's half diagonal (plus depth quantisation) of its centre.
    assert np.linalg.norm(e["pc_points"][0, 0, 0] - centre, axis=1).max() < 0.05


def test_resume_skips_written_episodes(demos, tmp_path):
    out, manifest, _ = demos
    target = tmp_path / "demos"
    target.mkdir()
    first = manifest["episodes"][0]
    (target / first["file"]).write_bytes((out / first["file"]).read_bytes())
    kept = dict(manifest, episodes=[first])
    (target / MANIFEST).write_text(json.dumps(kept))
    stamp = (target / first["file"]).stat().st_mtime_ns
    log = io.StringIO()
    again = record(BLOCKS, 2, target, seed=1000, point_cloud=True, problems="tower3", resume=True, log=log)
    assert "episode 1/2 seed 1000: already recorded" in log.getvalue()
    assert "episode 2/2 seed 1001 tower3: ok" in log.getvalue()
    assert (target / first["file"]).stat().st_mtime_ns == stamp
    assert [e["index"] for e in again["episodes"]] == [0, 1]
    assert json.loads((target / MANIFEST).read_text())["episodes"][1]["success"]


def test_benchmark_seeds_are_refused(tmp_path):
    with pytest.raises(TampError, match="seeds 0-9"):
        record(BLOCKS, 1, tmp_path, seed=5)
    from tamp.cli import main

    assert main(["demos", str(BLOCKS), "--episodes", "1", "--seed", "0", "--out", str(tmp_path)]) == 2
