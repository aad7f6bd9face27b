"""Robot model and IK: FK against PyBullet, the batched FK and Jacobian, the convex hulls, and
damped-least-squares IK with confirmed answers. Real PyBullet, no mocks."""

from __future__ import annotations

import time

import numpy as np
import pybullet as p
import pybullet_data
import pytest

from tamp.geometry.ik import pose_error, solve_ik
from tamp.geometry.hull import convex_hull, offset_hull
from tamp.geometry.robot import FINGER_OPENING, TCP_OFFSET, RobotModel
from tamp.geometry.scene import PANDA_HOME, PANDA_URDF
from tamp.geometry.transforms import Pose, quat_to_matrix


def rotation_angle(a: np.ndarray, b: np.ndarray) -> float:
    """Angle (rad) of the rotation between two 3x3 rotations."""
    cos = (np.trace(a.T @ b) - 1.0) / 2.0
    return float(np.arccos(np.clip(cos, -1.0, 1.0)))


@pytest.fixture()
def bullet():
    """A DIRECT PyBullet client with the Panda, fingers open as in RobotModel; disconnected after."""
    client = p.connect(p.DIRECT)
    try:
        body = p.loadURDF(
            f"{pybullet_data.getDataPath()}/{PANDA_URDF}", useFixedBase=True, physicsClientId=client
        )
        yield client, body
    finally:
        p.disconnect(client)


# ---------------------------------------------------------------------- the model


def test_model_structure(panda_model):
    r = panda_model
    assert r.arm_joints == [f"panda_joint{i}" for i in range(1, 8)]
    np.testing.assert_allclose(r.lower, [-2.9671, -1.8326, -2.9671, -3.1416, -2.9671, -0.0873, -2.9671], atol=1e-4)
    np.testing.assert_allclose(r.upper, [2.9671, 1.8326, 2.9671, 0.0, 2.9671, 3.8223, 2.9671], atol=1e-4)
    fingers = ["panda_leftfinger", "panda_rightfinger"]
    assert r.collision_links == [f"panda_link{i}" for i in range(8)] + ["panda_hand", *fingers]
    assert r.links[-1] == "tcp" and r.link_index["tcp"] == len(r.links) - 1
    assert RobotModel.load() is r  # cached per (urdf, base)
    assert RobotModel.load(base=Pose((1.0, 0.0, 0.0))) is not r


def test_adjacent_pairs(panda_model):
    adjacent = panda_model.adjacent
    for i in range(7):
        assert frozenset((f"panda_link{i}", f"panda_link{i + 1}")) in adjacent
    assert frozenset(("panda_link7", "panda_hand")) in adjacent  # through the geometry-less link8
    assert frozenset(("panda_hand", "panda_leftfinger")) in adjacent
    assert frozenset(("panda_leftfinger", "panda_rightfinger")) in adjacent  # no joint between them
    assert frozenset(("panda_link5", "panda_link7")) not in adjacent  # the wrist can fold onto itself
    assert frozenset(("panda_link1", "panda_hand")) not in adjacent


def test_fk_matches_pybullet(panda_model, bullet):
    client, body = bullet
    count = p.getNumJoints(body, physicsClientId=client)
    names = {p.getJointInfo(body, j, physicsClientId=client)[12].decode(): j for j in range(count)}
    for j in (names["panda_leftfinger"], names["panda_rightfinger"]):
        p.resetJointState(body, j, FINGER_OPENING, physicsClientId=client)
    Q = panda_model.sample(np.random.default_rng(7), 50)
    frames = panda_model.fk_batch(Q)
    worst_pos = worst_rot = 0.0
    for q, f in zip(Q, frames):
        for j, v in enumerate(q):
            p.resetJointState(body, j, v, physicsClientId=client)
        for name, j in names.items():
            state = p.getLinkState(body, j, computeForwardKinematics=True, physicsClientId=client)
            ours = f[panda_model.link_index[name]]
            worst_pos = max(worst_pos, float(np.abs(ours[:3, 3] - state[4]).max()))
            worst_rot = max(worst_rot, rotation_angle(ours[:3, :3], quat_to_matrix(state[5])))
    # PyBullet stores the URDF's origins in single precision: agreement is ~4e-7, not 1e-15.
    assert worst_pos < 1e-6, worst_pos
    assert worst_rot < 1e-6, worst_rot


def test_fk_with_base_pose():
    base = Pose.from_xyz_rpy((0.5, -0.2, 0.1), (0.0, 0.0, 0.7))
    moved, origin = RobotModel.load(base=base), RobotModel.load()
    q = np.array(PANDA_HOME)
    np.testing.assert_allclose(moved.tcp(q), base.matrix() @ origin.tcp(q), atol=1e-12)


def test_fk_batch_equals_single(panda_model):
    Q = panda_model.sample(np.random.default_rng(1), 20)
    batch = panda_model.fk_batch(Q)
    assert batch.shape == (20, len(panda_model.links), 4, 4)
    for q, frames in zip(Q, batch):
        single = panda_model.fk(q)
        for i, name in enumerate(panda_model.links):
            np.testing.assert_allclose(frames[i], single[name], atol=1e-12)
    np.testing.assert_allclose(panda_model.tcp_batch(Q), batch[:, panda_model.link_index["tcp"]], atol=1e-12)


def test_fk_batch_is_vectorised(panda_model):
    # one call for many configurations, each row the single-configuration FK (speed: benchmarks/geometry.py)
    Q = panda_model.sample(np.random.default_rng(2), 20_000)
    frames = panda_model.fk_batch(Q)
    assert frames.shape == (len(Q), len(panda_model.links), 4, 4)
    for i in (0, 7_777, len(Q) - 1):
        np.testing.assert_allclose(frames[i], panda_model.fk_array(Q[i]), atol=1e-12)


def test_tcp_frame(panda_model):
    q = np.array(PANDA_HOME)
    frames = panda_model.fk(q)
    hand, tcp = frames["panda_hand"], frames["tcp"]
    np.testing.assert_allclose(tcp, hand @ Pose((0.0, 0.0, TCP_OFFSET)).matrix(), atol=1e-12)
    np.testing.assert_allclose(tcp[:3, 2], [0.0, 0.0, -1.0], atol=2e-3)  # home: gripper points down
    fingers = (frames["panda_leftfinger"][:3, 3] + frames["panda_rightfinger"][:3, 3]) / 2
    np.testing.assert_allclose(np.cross(tcp[:3, 2], fingers - tcp[:3, 3]), 0.0, atol=1e-9)  # on the axis


def test_jacobian_matches_finite_differences(panda_model):
    eps = 1e-6
    for q in panda_model.sample(np.random.default_rng(3), 5):
        jac = panda_model.jacobian(q)
        numeric = np.zeros((6, 7))
        for k in range(7):
            dq = np.zeros(7)
            dq[k] = eps
            plus, minus = panda_model.tcp(q + dq), panda_model.tcp(q - dq)
            numeric[:3, k] = (plus[:3, 3] - minus[:3, 3]) / (2 * eps)
            d = plus[:3, :3] @ minus[:3, :3].T  # ~ I + skew(w) * 2 eps
            numeric[3:, k] = np.array([d[2, 1] - d[1, 2], d[0, 2] - d[2, 0], d[1, 0] - d[0, 1]]) / (4 * eps)
        np.testing.assert_allclose(jac, numeric, atol=1e-6)


# ---------------------------------------------------------------------- hulls


def test_convex_hull_of_a_cube_with_inner_points():
    rng = np.random.default_rng(0)
    corners = np.array([[x, y, z] for x in (0, 1) for y in (0, 1) for z in (0, 1)], dtype=float)
    face_points = np.column_stack([rng.uniform(0, 1, 50), rng.uniform(0, 1, 50), np.zeros(50)])  # coplanar
    vertices, faces = convex_hull(np.vstack([corners, rng.uniform(0.1, 0.9, (200, 3)), face_points]))
    assert len(vertices) == 8 and len(faces) == 12
    tri = vertices[faces]
    normals = np.cross(tri[:, 1] - tri[:, 0], tri[:, 2] - tri[:, 0])
    assert np.all(np.einsum("fi,fi->f", normals, tri[:, 0] - 0.5) > 0)  # outward


def test_link_hulls_contain_their_meshes(panda_model):
    for link in panda_model.collision_links:
        vertices, faces = panda_model.hull(link)
        points = panda_model.geometry[link][0].points()
        tri = vertices[faces]
        normals = np.cross(tri[:, 1] - tri[:, 0], tri[:, 2] - tri[:, 0])
        normals /= np.linalg.norm(normals, axis=1, keepdims=True)
        offsets = np.einsum("fi,fi->f", normals, tri[:, 0])
        assert (points @ normals.T - offsets).max() < 1e-9, link
        assert len(vertices) - len(faces) * 3 // 2 + len(faces) == 2, link  # a closed sphere-like surface


def test_offset_hull_contains_the_grown_hull(panda_model):
    directions = np.random.default_rng(0).normal(size=(20_000, 3))
    directions /= np.linalg.norm(directions, axis=1, keepdims=True)
    radius = 0.002
    for link in panda_model.collision_links:
        hull = panda_model.hull(link)[0]
        grown = panda_model.hull(link, 0, radius)[0]
        # Support functions: the grown hull's is the hull's plus the radius, in every direction.
        excess = (grown @ directions.T).max(axis=0) - (hull @ directions.T).max(axis=0) - radius
        assert excess.min() >= -1e-12, link
        assert excess.max() <= radius, link  # conservative, but not by more than the radius here
    corners = np.array([[x, y, z] for x in (0, 1) for y in (0, 1) for z in (0, 1)], dtype=float)
    vertices, _ = offset_hull(*convex_hull(corners), 0.01)
    assert len(vertices) == 8
    assert np.abs(vertices - 0.5).min() >= 0.51 - 1e-12  # every face plane moved out by r...
    assert np.abs(vertices - 0.5).max() <= 0.52  # ...and the corners not much further


# ---------------------------------------------------------------------- IK


def test_ik_solves_reachable_targets(panda_model):
    rng = np.random.default_rng(11)
    for k, q in enumerate(panda_model.sample(rng, 20)):
        target = panda_model.tcp(q)
        answer = solve_ik(panda_model, target, rng=np.random.default_rng(k))
        assert answer is not None, k
        assert panda_model.within_limits(answer)
        pos, ang = pose_error(panda_model.tcp(answer)[None], target)
        assert pos[0] <= 1e-3 and ang[0] <= 1e-2


def test_ik_from_a_nearby_seed_stays_near(panda_model):
    q = np.array(PANDA_HOME)
    target = panda_model.tcp(q)
    target[:3, 3] += [0.05, -0.03, 0.02]
    answer = solve_ik(panda_model, target, seed_q=q, restarts=0)
    assert answer is not None
    assert np.abs(answer - q).max() < 0.5


def test_ik_free_yaw_accepts_any_rotation_about_z(panda_model):
    q = np.array(PANDA_HOME)
    target = panda_model.tcp(q) @ Pose.from_xyz_rpy((0, 0, 0), (0, 0, 2.5)).matrix()
    target[:3, 3] += [0.1, 0.1, -0.1]
    answer = solve_ik(panda_model, target, seed_q=q, free_yaw=True, rng=np.random.default_rng(0))
    assert answer is not None
    reached = panda_model.tcp(answer)
    np.testing.assert_allclose(reached[:3, 3], target[:3, 3], atol=1e-3)
    assert np.arccos(np.clip(reached[:3, 2] @ target[:3, 2], -1, 1)) <= 1e-2


def test_ik_is_deterministic_for_a_seed(panda_model):
    target = panda_model.tcp(panda_model.sample(np.random.default_rng(5)))
    a = solve_ik(panda_model, target, rng=np.random.default_rng(42))
    b = solve_ik(panda_model, target, rng=np.random.default_rng(42))
    assert a is not None and np.array_equal(a, b)


def test_ik_unreachable_target_returns_none_quickly(panda_model):
    target = np.eye(4)
    target[:3, 3] = [2.0, 0.0, 0.5]  # 2 m away: beyond the reach bound
    start = time.perf_counter()
    assert solve_ik(panda_model, target, rng=np.random.default_rng(0)) is None
    assert time.perf_counter() - start < 0.5
    # Within the reach bound but impossible (straight up, gripper pointing down): iterates, still fast.
    target = np.diag([1.0, -1.0, -1.0, 1.0])
    target[:3, 3] = [0.0, 0.0, 1.4]
    start = time.perf_counter()
    assert solve_ik(panda_model, target, rng=np.random.default_rng(0)) is None
    assert time.perf_counter() - start < 0.5
