"""The edge certificate: its motion bounds really bound motion, and what it calls free is free.

Ground truth is independent of the bounds: forward kinematics of the hull vertices for the
first two tests, and a dense discrete check at 0.001 rad per joint for the certifier."""

from __future__ import annotations

import math

import numpy as np
import pytest

from tamp.geometry.certify import EdgeCertifier
from tamp.geometry.collision import PYBULLET_MARGIN, CollisionWorld
from tamp.geometry.scene import PANDA_HOME, Box, Grasp, Scene
from tamp.geometry.transforms import Pose

DENSE = 0.001  # rad per joint: the oracle's step


def dense_states(a: np.ndarray, b: np.ndarray, step: float = DENSE) -> np.ndarray:
    n = max(1, math.ceil(float(np.abs(b - a).max()) / step))
    return a + (np.arange(n + 1)[:, None] / n) * (b - a)


@pytest.fixture(scope="module")
def world(panda_model, table_scene) -> CollisionWorld:
    return CollisionWorld(panda_model, table_scene, padding=PYBULLET_MARGIN)


@pytest.fixture(scope="module")
def holding_world(panda_model, table_scene) -> CollisionWorld:
    """The robot holding a 4 x 4 x 12 cm box 2 cm below the tcp."""
    name = table_scene.movable()[0]
    body = table_scene.bodies[name]
    bodies = dict(table_scene.bodies)
    bodies[name] = type(body)(name, Box((0.04, 0.04, 0.12)), body.pose, body.movable)
    scene = Scene(table_scene.robot, bodies, held=Grasp(name, Pose((0.0, 0.0, 0.02))))
    return CollisionWorld(panda_model, scene, padding=PYBULLET_MARGIN)


def test_joint_radii_bound_the_motion_of_every_hull_vertex(panda_model):
    robot = panda_model
    rng = np.random.default_rng(1)
    worst = 0.0
    for _ in range(200):
        q = robot.sample(rng)
        dq = rng.uniform(-0.3, 0.3, size=len(q)) * (rng.random(len(q)) < 0.6)
        frames = robot.fk_batch(np.stack([q, q + dq]))
        for link in robot.collision_links:
            i = robot.link_index[link]
            for k, element in enumerate(robot.geometry[link]):
                v = robot.hull(link, k)[0] @ element.origin[:3, :3].T + element.origin[:3, 3]
                moved = [v @ f[i, :3, :3].T + f[i, :3, 3] for f in frames]
                motion = float(np.linalg.norm(moved[1] - moved[0], axis=1).max())
                bound = float(robot.joint_radii(link, v) @ np.abs(dq))
                assert motion <= bound + 1e-12, (link, motion, bound)
                worst = max(worst, motion / bound if bound else 0.0)
    assert worst > 0.3  # the bound is not vacuous: some motion comes near it


@pytest.mark.parametrize("which", ["empty-hand", "holding"])
def test_pair_clearance_changes_no_faster_than_the_pair_radii(which, world, holding_world):
    """The certificate's premise: |c(q') - c(q)| <= pair_radii . |q' - q| for every pair."""
    w = world if which == "empty-hand" else holding_world
    radii = w.pair_radii()
    rng = np.random.default_rng(2)
    checked = 0
    for _ in range(40):
        q = w.robot.sample(rng)
        dq = rng.uniform(-0.1, 0.1, size=len(q))
        bounds, poses = w.clearance_bounds(np.stack([q, q + dq]))
        for k in range(len(radii)):
            c0, c1 = (w.pair_clearance(poses[n], k) for n in (0, 1))
            assert bounds[0, k] <= max(c0, 0.0) + 1e-9  # the box gap is a lower bound
            if c0 > 0 and c1 > 0:
                assert abs(c1 - c0) <= radii[k] @ np.abs(dq) + 1e-6, w._pair_names[k]
                checked += 1
    assert checked > 1000


def near_edges(w: CollisionWorld, rng: np.random.Generator, n: int) -> list[tuple[np.ndarray, np.ndarray]]:
    """Edges of up to 0.4 rad per joint starting at a free state within 5 cm of contact."""
    out = []
    while len(out) < n:
        q = w.robot.sample(rng)
        if not w.valid(q) or w.distance(q) > 0.05:
            continue
        out.append((q, np.clip(q + rng.uniform(-0.4, 0.4, size=len(q)), w.robot.lower, w.robot.upper)))
    return out


@pytest.mark.parametrize("which", ["empty-hand", "holding"])
def test_certified_edges_are_free_at_a_dense_resolution(which, world, holding_world):
    w = world if which == "empty-hand" else holding_world
    certifier = EdgeCertifier(w)
    rng = np.random.default_rng(3)
    verdicts = []
    for a, b in near_edges(w, rng, 30):
        free = certifier.first_invalid_edge(np.stack([a, b])) is None
        truth = bool(w.check_batch(dense_states(a, b)).all())
        if free:
            assert truth, "the certifier called an edge free that collides"
        verdicts.append((free, truth))
    assert any(f for f, _ in verdicts) and any(not t for _, t in verdicts)


def test_first_invalid_edge_names_the_blocked_edge(world, panda_model):
    home = np.array(PANDA_HOME)
    down = home.copy()
    down[1] = 1.7  # the arm folded down through the table
    path = np.stack([home, home + 0.05, down])
    certifier = EdgeCertifier(world)
    assert certifier.first_invalid_edge(path) == 1
    assert certifier.first_invalid_edge(path[:2]) is None
    assert certifier.edges_free(home[None])


# ---------------------------------------------------------------------- self-pair tables


@pytest.fixture(scope="module")
def bare_world(panda_model) -> CollisionWorld:
    """No scene bodies, no padding: a self pair's clearance is the hulls' distance."""
    return CollisionWorld(panda_model, Scene())


def test_self_pair_tables_bound_the_exact_distance(bare_world, panda_model):
    w, robot = bare_world, panda_model
    tabled = np.flatnonzero(w._st_has)
    assert len(tabled) >= 8  # the Panda's pairs two joints apart (and the hand's one apart)
    rng = np.random.default_rng(4)
    q = robot.sample(rng, 400)
    _, poses = w.clearance_bounds(q)
    n_env, tight = len(w._env_a), 0.0
    for k in tabled.tolist():
        j, lower, width, shape = w._st_joint[:, k], w._st_lower[:, k], w._st_width[:, k], w._st_shape[:, k]
        cell = np.floor((q[:, j] - lower) / width).astype(int)
        bound = w._st_bound[w._st_offset[k] + cell[:, 0] * shape[1] + cell[:, 1]]
        exact = np.array([w.pair_clearance(p, n_env + k) for p in poses])
        assert np.all(bound <= exact + 1e-9), w._pair_names[n_env + k]
        tight = max(tight, float(np.max(bound / np.maximum(exact, 1e-9))))
    assert tight > 0.5  # and the bound is not vacuous


def test_self_pair_tables_do_not_change_a_verdict(panda_model, table_scene):
    """check_batch with the tables equals check_batch without them, self-collisions included."""
    with_tables = CollisionWorld(panda_model, table_scene)
    without = CollisionWorld(panda_model, table_scene)
    without._st_has[:] = False
    rng = np.random.default_rng(5)
    q = panda_model.sample(rng, 3000)
    q[:1000, 5:] = rng.uniform(panda_model.lower[5:], panda_model.upper[5:], size=(1000, 2))
    verdict = with_tables.check_batch(q)
    np.testing.assert_array_equal(verdict, without.check_batch(q))
    assert [with_tables.valid(x) for x in q[:300]] == verdict[:300].tolist()
    assert not verdict.all() and verdict.any()
    assert with_tables._self_apart(q, np.arange(len(q)), np.full(len(q), int(np.flatnonzero(with_tables._st_has)[0]))).any()
