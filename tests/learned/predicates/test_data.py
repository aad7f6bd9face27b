"""The labelled data: geometric labels, two cameras (under the rack), resumable parts."""

from __future__ import annotations

import io

import numpy as np
import tamp
from tamp.geometry.transforms import Pose

from tests.learned.predicates.conftest import BLOCKS, TABLEENV


def _tower3(seed: int = 1000):
    domain = tamp.load_domain(str(BLOCKS / "domain.pddl"))
    return tamp.load_problem(str(BLOCKS / "problems" / "tower3.pddl"), domain, seed=seed)


def test_labels_are_the_geometric_classifiers_on_a_block_placed_on_another():
    from tamp.execute.observe import classify
    from tamp.learned.predicates.clouds import Renderer
    from tamp.learned.predicates.data import State, state_instances
    from tamp.learned.predicates.model import POINTS

    problem = _tower3()
    scene = problem.initial_scene
    x, y, _ = scene.body("green").pose.position
    scene = scene.with_pose("red", Pose((x, y, 0.0755), scene.body("green").pose.quat))  # red on green
    rng = np.random.default_rng(0)
    with Renderer(scene) as renderer:
        items = state_instances(problem, renderer, State(scene, (0.04, 0.04), "initial"), rng)
    labels = {(name, *args): value for name, args, value, _, _ in items}
    assert labels[("on", "red", "green")] is True and labels[("on", "green", "red")] is False
    geometric = classify(problem, scene)
    assert {a for a, v in labels.items() if v} == {a for a in geometric if a[0] in ("on", "inhand")}
    points, segments = items[0][3], items[0][4]
    assert points.shape == (POINTS, 3) and segments.shape == (POINTS,) and set(np.unique(segments)) <= {0, 1, 2}


def test_the_side_camera_sees_a_box_under_the_rack():
    from tamp.learned.predicates.clouds import Renderer
    from tamp.learned.skills.demos import point_clouds
    from tamp.geometry.classifiers import classify

    domain = tamp.load_domain(str(TABLEENV / "domain.pddl"))
    problem = tamp.load_problem(str(TABLEENV / "problems" / "task2-table-then-under.pddl"), domain, seed=1000)
    scene = problem.initial_scene.with_pose("cyan", Pose((0.55, -0.38, 0.0251)))
    assert classify(scene, "under", ("cyan", "rack"))
    with Renderer(scene) as renderer:
        clouds = renderer.clouds(scene, (0.04, 0.04), np.random.default_rng(0))
        renderer._place(scene, np.eye(4), (0.04, 0.04))
        _, seen = point_clouds(renderer.world, ["cyan"], 1, 8, np.random.default_rng(0))
    assert seen[0] == 0  # the front camera alone does not see it
    assert len(clouds["cyan"]) > 0 and np.allclose(clouds["cyan"].mean(axis=0), (0.55, -0.38, 0.025), atol=0.03)


def test_data_has_both_splits_with_positives_and_resumes(tiny_data):
    from tamp.learned.predicates.data import build, load

    out, manifest, log = tiny_data
    assert [s["split"] for s in manifest["sets"]] == ["train", "held_out"]
    assert all(s["plan_states"] > 0 for s in manifest["sets"])  # states along the bfs plan
    _, splits = load(out)
    for split in ("train", "held_out"):
        assert set(splits[split]) == {"on", "inhand"}
        for data in splits[split].values():
            assert 0 < data.label.sum() < len(data)
    assert "predicate-data: [1/2] blocks/tower3/1000 (train)" in log
    again = io.StringIO()
    build([BLOCKS], out, [1000], [5000], resume=True, problems="tower3", command="test", log=again)
    assert again.getvalue().count("already made") == 2


def test_overlapping_seed_ranges_are_refused(tmp_path):
    import pytest
    from tamp.errors import TampError
    from tamp.learned.predicates.data import build

    with pytest.raises(TampError, match="overlap"):
        build([BLOCKS], tmp_path, [1000, 1001], [1001], problems="tower3", log=io.StringIO())


def test_plan_states_hold_with_the_fingers_closed_and_the_wrist_camera_sees_the_grasp():
    from tamp.learned.predicates.clouds import HAND, Renderer
    from tamp.learned.predicates.data import plan_states

    problem = _tower3()
    plan = tamp.plan(problem, "bfs", seed=1000)
    states = plan_states(problem, plan.geometry, np.random.default_rng(0))
    held = [s for s in states if s.scene.held is not None]
    free = [s for s in states if s.scene.held is None]
    assert held and free
    assert all(abs(f - 0.0255) < 1e-3 for s in held for f in s.fingers)  # closed on a 5 cm block
    assert all(f == 0.04 for s in free for f in s.fingers)
    state = held[-1]
    with Renderer(problem.initial_scene) as renderer:
        clouds = renderer.clouds(state.scene, state.fingers, np.random.default_rng(0), points=64)
    block = state.scene.body(state.scene.held.body).pose.position
    assert len(clouds[state.scene.held.body]) == 3 * 64  # seen by all three cameras
    assert np.sum(np.linalg.norm(clouds[HAND] - block, axis=1) < 0.05) > 20  # the fingers around it
