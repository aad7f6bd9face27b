"""Motion planning: OMPL behind a validity callable, the straight-line shortcut, failure
statuses, seeding, and Cartesian segments. Real OMPL throughout; the synthetic checks are
axis-aligned boxes in a 7-D joint space, so the ground truth is exact."""

from __future__ import annotations

import hashlib
import math
import os
import subprocess
import sys
import textwrap
import time

import numpy as np
import pytest

from tamp import TampError
from tamp.geometry.motion import (
    COUNTED_PLANNERS,
    EDGE_STEP,
    MotionResult,
    available_planners,
    cartesian_path,
    densify,
    first_invalid_edge,
    interpolate,
    plan_motion,
)

DOF = 7
LOWER = np.full(DOF, -math.pi)
UPPER = np.full(DOF, math.pi)
START = np.array([-1.5, 0, 0, 0, 0, 0, 0], dtype=float)
GOAL = np.array([1.5, 0, 0, 0, 0, 0, 0], dtype=float)


def box_valid(q: np.ndarray) -> bool:
    """Free unless inside a wall |q0| < 0.5 that spans |qi| < 2 in the other joints, so
    the straight line from START to GOAL is blocked and a detour exists."""
    q = np.asarray(q)
    return not (abs(q[0]) < 0.5 and bool(np.all(np.abs(q[1:]) < 2.0)))


def box_valid_batch(Q: np.ndarray) -> np.ndarray:
    Q = np.asarray(Q)
    return ~((np.abs(Q[:, 0]) < 0.5) & np.all(np.abs(Q[:, 1:]) < 2.0, axis=1))


def assert_good_path(result: MotionResult, start: np.ndarray, goal: np.ndarray, valid, resolution: float = 0.05) -> None:
    assert result.status == "solved", result.reason
    path = result.path
    assert path is not None and path.shape[1] == DOF and len(path) >= 2
    np.testing.assert_array_equal(path[0], start)
    np.testing.assert_array_equal(path[-1], goal)
    assert np.abs(np.diff(path, axis=0)).max() <= resolution + 1e-12
    assert all(valid(q) for q in path)
    assert np.all(path >= LOWER) and np.all(path <= UPPER)
    assert result.length == pytest.approx(float(np.linalg.norm(np.diff(path, axis=0), axis=1).sum()))


# ---------------------------------------------------------------------- planning


def test_rrtconnect_goes_around_a_box():
    result = plan_motion(box_valid, START, GOAL, LOWER, UPPER, seed=1, valid_batch=box_valid_batch)
    assert_good_path(result, START, GOAL, box_valid)
    assert not result.straight_line
    assert result.planner == "RRTConnect"
    assert result.length > np.linalg.norm(GOAL - START)  # a detour
    # Some waypoint leaves the wall's cross-section in a joint other than q0.
    assert np.abs(result.path[:, 1:]).max() >= 2.0


def test_without_batch_checker_and_without_simplification():
    result = plan_motion(box_valid, START, GOAL, LOWER, UPPER, seed=2, simplify=False)
    assert_good_path(result, START, GOAL, box_valid)
    simplified = plan_motion(box_valid, START, GOAL, LOWER, UPPER, seed=2)
    assert simplified.length <= result.length + 1e-9


@pytest.mark.parametrize("resolution", [0.02, 0.1])
def test_resolution_is_respected(resolution):
    result = plan_motion(box_valid, START, GOAL, LOWER, UPPER, seed=3, resolution=resolution)
    assert_good_path(result, START, GOAL, box_valid, resolution)


def test_straight_line_when_free_is_checked_in_two_batch_calls():
    calls = {"valid": 0, "batch": 0, "rows": 0}

    def valid(q):
        calls["valid"] += 1
        return True

    def valid_batch(Q):
        calls["batch"] += 1
        calls["rows"] += len(Q)
        return np.ones(len(Q), dtype=bool)

    start, goal = np.zeros(DOF), np.full(DOF, 0.3)
    result = plan_motion(valid, start, goal, LOWER, UPPER, valid_batch=valid_batch)
    # Coarse states, then the rest: every state of the returned waypoints' edges
    # EDGE_STEP apart, ends excluded (checked first), once.
    assert calls["batch"] == 2 and calls["rows"] == len(densify(result.path, EDGE_STEP)) - 2
    assert calls["valid"] == 2  # start and goal only
    assert_good_path(result, start, goal, valid)
    assert result.straight_line
    assert result.length == pytest.approx(np.linalg.norm(goal - start))
    # The straight line's waypoints are evenly spaced on the segment.
    assert len(result.path) == math.ceil(np.linalg.norm(goal - start) / 0.05) + 1


def test_interpolate_keeps_vertices_and_step():
    waypoints = np.array([[0.0, 0.0], [1.0, 0.0], [1.0, 0.33]])
    path = interpolate(waypoints, 0.1)
    for w in waypoints:
        assert np.any(np.all(np.isclose(path, w), axis=1))
    assert np.linalg.norm(np.diff(path, axis=0), axis=1).max() <= 0.1 + 1e-12
    assert len(path) == 1 + 10 + 4


def test_densify_bounds_the_per_joint_step_and_keeps_vertices():
    waypoints = np.array([[0.0, 0.0], [0.1, 0.0], [0.1, 0.033], [0.1, 0.033]])
    dense = densify(waypoints, 0.01)
    assert len(dense) == 1 + 10 + 4 + 1  # a zero-length edge still counts one step
    assert np.abs(np.diff(dense, axis=0)).max() <= 0.01 + 1e-12
    for w in waypoints:
        assert np.any(np.all(np.isclose(dense, w), axis=1))


def thin_wall_valid(q: np.ndarray) -> bool:
    """A wall 0.03 rad thick at 0.01 < q0 < 0.04: between two states 0.05 apart on the line
    from START to GOAL (q0 = 0.0 and 0.05), so only a check finer than 0.03 rad sees it."""
    q = np.asarray(q)
    return not (0.01 < q[0] < 0.04 and bool(np.all(np.abs(q[1:]) < 2.0)))


def thin_wall_batch(Q: np.ndarray) -> np.ndarray:
    return np.fromiter((thin_wall_valid(q) for q in Q), dtype=bool, count=len(Q))


def test_first_invalid_edge_finds_a_wall_between_free_waypoints():
    path = interpolate(np.stack([START, GOAL]), 0.05)  # the waypoints skip the wall
    assert all(thin_wall_valid(q) for q in path)
    bad = first_invalid_edge(path, thin_wall_valid, thin_wall_batch)
    assert bad is not None and path[bad][0] <= 0.01 and path[bad + 1][0] >= 0.04
    assert first_invalid_edge(path, thin_wall_valid, thin_wall_batch, max_step=0.05) is None
    assert first_invalid_edge(path[:10], thin_wall_valid) is None


@pytest.mark.parametrize(
    "planner,batch",
    [("RRTConnect", thin_wall_batch), ("RRTConnect", None), ("KPIECE1", thin_wall_batch)],
    ids=["batch-validator", "ompl-validator", "kpiece-ompl-validator"],
)
def test_no_returned_edge_crosses_a_wall_thinner_than_the_waypoint_step(planner, batch):
    for seed in range(3):
        result = plan_motion(thin_wall_valid, START, GOAL, LOWER, UPPER, planner=planner, seed=seed, valid_batch=batch)
        assert_good_path(result, START, GOAL, thin_wall_valid)
        assert not result.straight_line
        dense = densify(result.path, 0.001)
        assert all(thin_wall_valid(q) for q in dense), f"seed {seed}: an edge crosses the wall"


# ---------------------------------------------------------------------- failures


def test_start_invalid_names_the_contact():
    q_bad = np.zeros(DOF)
    result = plan_motion(box_valid, q_bad, GOAL, LOWER, UPPER, explain=lambda q: "panda_link5 with rack")
    assert result.status == "start-invalid" and result.path is None and not result
    assert result.reason == "start configuration in collision: panda_link5 with rack"


def test_goal_invalid_without_explain_and_outside_limits():
    result = plan_motion(box_valid, START, np.zeros(DOF), LOWER, UPPER)
    assert result.status == "goal-invalid"
    assert result.reason == "goal configuration is invalid"
    beyond = GOAL.copy()
    beyond[3] = 4.0
    result = plan_motion(box_valid, START, beyond, LOWER, UPPER)
    assert result.status == "goal-invalid"
    assert "outside the joint limits: joint 3 = 4.0000 > 3.1416" in result.reason


def test_enclosed_goal_times_out_with_the_limit_in_the_reason():
    def enclosed(q):
        d = np.abs(np.asarray(q) - GOAL).max()
        return not (0.3 < d < 0.6)  # a hollow box around the goal

    result = plan_motion(enclosed, START, GOAL, LOWER, UPPER, time_limit=0.2, seed=4)
    assert result.status in ("timeout", "no-path")
    assert result.path is None and result.length == 0.0
    assert "0.2 s" in result.reason
    assert 0.15 <= result.seconds < 2.0


def enclosed_batch(Q: np.ndarray) -> np.ndarray:
    """A hollow box around the goal: no path to it exists."""
    d = np.abs(np.asarray(Q) - GOAL).max(axis=1)
    return ~((0.3 < d) & (d < 0.6))


class Counted:
    """A batch validity check that counts the states it is asked about and can be made
    slow, as a loaded machine is."""

    def __init__(self, batch, delay: float = 0.0) -> None:
        self._batch = batch
        self.states = 0
        self.delay = delay

    def valid(self, q) -> bool:
        return bool(self.batch(np.asarray(q, dtype=float)[None])[0])

    def batch(self, Q) -> np.ndarray:
        Q = np.asarray(Q, dtype=float)
        self.states += len(Q)
        if self.delay:
            time.sleep(self.delay * len(Q))
        return self._batch(Q)


@pytest.mark.parametrize("planner", ["RRTConnect", "KPIECE1"])
def test_a_check_limit_ends_an_infeasible_query_after_that_many_states(planner):
    checker = Counted(enclosed_batch)
    batch = checker.batch if planner == "RRTConnect" else None
    result = plan_motion(checker.valid, START, GOAL, LOWER, UPPER, planner=planner, time_limit=60.0, seed=4,
                         valid_batch=batch, check_limit=3000)  # fmt: skip
    assert result.status == "timeout" and result.path is None
    assert "no path within 3000 checked states" in result.reason, result.reason
    # the start, the goal, the straight line, and at most one edge's batch past the limit
    line = len(densify(interpolate(np.stack([START, GOAL]), 0.05), EDGE_STEP))
    assert 3000 <= checker.states <= 3000 + line + 2 + 100


def test_a_check_limit_gives_the_same_answer_on_a_slow_machine():
    """The budget is states, not seconds: with a checker made slow (a loaded machine), the
    same seed checks the same states and gives the same answer, found or not."""
    for batch, status in ((box_valid_batch, "solved"), (enclosed_batch, "timeout")):
        runs = []
        for delay in (0.0, 2e-5):
            checker = Counted(batch, delay)
            result = plan_motion(checker.valid, START, GOAL, LOWER, UPPER, seed=7, time_limit=60.0,
                                 check_limit=4000, valid_batch=checker.batch)  # fmt: skip
            assert result.status == status, result.reason
            runs.append((result.path, checker.states))
        assert runs[0][1] == runs[1][1]
        if status == "solved":
            np.testing.assert_array_equal(runs[0][0], runs[1][0])


def test_a_check_limit_does_not_apply_to_a_multithreaded_planner():
    # PRM checks its termination condition on a helper thread: a Python condition would
    # deadlock, so it keeps the time limit (which a check limit of 1 does not shorten). PRM
    # returns at its first solution; the 3 s are for a loaded machine.
    result = plan_motion(box_valid, START, GOAL, LOWER, UPPER, planner="PRM", time_limit=3.0, seed=5, check_limit=1)
    assert_good_path(result, START, GOAL, box_valid)


# ---------------------------------------------------------------------- planners


@pytest.mark.parametrize("name", ["RRT", "KPIECE1", "BKPIECE1", "LBKPIECE1", "PRM", "RRTstar", "BITstar"])
def test_planner_selected_by_name(name):
    assert name in available_planners()
    # A counted planner gets a budget in checked states, so a loaded machine gives the same
    # answer. The others take seconds only: anytime ones (RRTstar, BITstar) refine until the
    # limit, and 0.5 s found no path for RRTstar with four processes on two cores.
    if name in COUNTED_PLANNERS:
        budget = {"time_limit": 60.0, "check_limit": 20_000}
    else:
        budget = {"time_limit": 2.0}
    result = plan_motion(box_valid, START, GOAL, LOWER, UPPER, planner=name, seed=5, **budget)
    assert result.planner == name
    assert_good_path(result, START, GOAL, box_valid)


def test_unknown_planner_lists_the_available_ones():
    with pytest.raises(TampError) as info:
        plan_motion(box_valid, START, GOAL, LOWER, UPPER, planner="NoSuchPlanner")
    message = str(info.value)
    assert "NoSuchPlanner" in message
    assert "RRTConnect" in message and "KPIECE1" in message


def test_shape_mismatch_is_a_value_error():
    with pytest.raises(ValueError):
        plan_motion(box_valid, START[:6], GOAL, LOWER, UPPER)


def path_digest(path: np.ndarray) -> str:
    return hashlib.sha256(np.ascontiguousarray(path).tobytes()).hexdigest()


@pytest.mark.parametrize("batch", [None, box_valid_batch], ids=["per-state", "batched"])
def test_same_seed_same_path(batch):
    first = plan_motion(box_valid, START, GOAL, LOWER, UPPER, seed=7, valid_batch=batch)
    other = plan_motion(box_valid, START, GOAL, LOWER, UPPER, seed=8, valid_batch=batch)
    second = plan_motion(box_valid, START, GOAL, LOWER, UPPER, seed=7, valid_batch=batch)
    assert not first.straight_line
    np.testing.assert_array_equal(first.path, second.path)
    assert first.path.shape != other.path.shape or not np.array_equal(first.path, other.path)


# ---------------------------------------------------------------------- process exit

SUBPROCESS = textwrap.dedent(
    """
    import hashlib, numpy as np
    import tests.geometry.test_motion as t
    from tamp.geometry.motion import plan_motion
    r = plan_motion(t.box_valid, t.START, t.GOAL, t.LOWER, t.UPPER, seed=7)
    print(t.path_digest(r.path))
    # With a batch checker OMPL gets a Python MotionValidator subclass: released too.
    r = plan_motion(t.box_valid, t.START, t.GOAL, t.LOWER, t.UPPER, seed=7, valid_batch=t.box_valid_batch)
    assert r.status == "solved"
    # A validity callable that raises: the error reaches the caller, and the OMPL
    # objects of the failed call are still released before exit.
    def broken(q):
        if q[0] > -1.0:
            raise RuntimeError("checker broke")
        return t.box_valid(q)
    try:
        plan_motion(broken, t.START, t.GOAL, t.LOWER, t.UPPER, seed=7)
    except RuntimeError as exc:
        print("raised", exc)
    """
)


def test_no_nanobind_leak_warnings_at_exit_and_seed_holds_across_processes():
    root = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
    proc = subprocess.run(
        [sys.executable, "-c", SUBPROCESS], capture_output=True, text=True, cwd=root, timeout=120, check=False
    )
    assert proc.returncode == 0, proc.stderr
    assert "leaked" not in proc.stderr, proc.stderr
    assert "nanobind" not in proc.stderr, proc.stderr
    lines = proc.stdout.split()
    assert "raised" in proc.stdout and "checker broke" in proc.stdout
    here = plan_motion(box_valid, START, GOAL, LOWER, UPPER, seed=7)
    assert lines[0] == path_digest(here.path)


# ---------------------------------------------------------------------- Cartesian


@pytest.fixture(scope="module")
def panda():
    from tamp.geometry.robot import RobotModel

    return RobotModel.load()


def test_cartesian_approach_is_straight(panda):
    from tamp.geometry.scene import PANDA_HOME

    q0 = np.array(PANDA_HOME)
    target = panda.tcp(q0)
    target[2, 3] -= 0.10
    result = cartesian_path(panda, q0, target, lambda q: True)
    assert result.status == "solved", result.reason
    assert result.planner == "cartesian"
    path = result.path
    np.testing.assert_array_equal(path[0], q0)
    assert np.abs(np.diff(path, axis=0)).max() <= 0.05
    start_p = panda.tcp(q0)[:3, 3]
    for q in path:
        t = panda.tcp(q)
        off = t[:3, 3] - start_p
        assert np.linalg.norm(off[:2]) < 0.005  # on the vertical line
        assert np.allclose(t[:3, :3], target[:3, :3], atol=0.02)  # orientation held
    np.testing.assert_allclose(panda.tcp(path[-1])[:3, 3], target[:3, 3], atol=1e-3)


def test_cartesian_blocked_names_progress_and_contact(panda):
    from tamp.geometry.scene import PANDA_HOME

    q0 = np.array(PANDA_HOME)
    z0 = panda.tcp(q0)[2, 3]
    target = panda.tcp(q0)
    target[2, 3] -= 0.10
    floor = z0 - 0.04  # a "table" 4 cm below the tcp

    result = cartesian_path(panda, q0, target, lambda q: panda.tcp(q)[2, 3] > floor, explain=lambda q: "panda_hand with table")
    assert result.status == "blocked" and result.path is None
    assert result.reason == "Cartesian path blocked at 50%: panda_hand with table"


def test_cartesian_unreachable_target_fails_cleanly(panda):
    from tamp.geometry.scene import PANDA_HOME

    q0 = np.array(PANDA_HOME)
    target = panda.tcp(q0)
    target[0, 3] += 1.0  # beyond the arm's reach
    result = cartesian_path(panda, q0, target, lambda q: True)
    assert result.status in ("ik-failed", "joint-jump", "deviation")
    assert result.path is None
    assert "%" in result.reason


def test_cartesian_edge_between_free_waypoints_is_checked(panda):
    from tamp.geometry.scene import PANDA_HOME

    q0 = np.array(PANDA_HOME)
    target = panda.tcp(q0)
    target[2, 3] -= 0.10
    free = cartesian_path(panda, q0, target, lambda q: True).path
    steps = np.abs(np.diff(free, axis=0))
    k, j = np.unravel_index(int(np.argmax(steps)), steps.shape)  # the largest joint move
    lo_j, hi_j = sorted((free[k, j], free[k + 1, j]))
    band = (lo_j + 0.4 * (hi_j - lo_j), hi_j - 0.4 * (hi_j - lo_j))  # strictly between them

    def valid(q):
        return not band[0] < q[j] < band[1]

    assert all(valid(q) for q in free)  # every waypoint is free: only the edge is not
    batch = lambda Q: np.array([valid(q) for q in Q])  # noqa: E731
    step = (hi_j - lo_j) / 20
    result = cartesian_path(panda, q0, target, valid, valid_batch=batch, edge_step=step)
    assert result.status == "blocked" and result.path is None
    assert "between waypoints" in result.reason
    assert cartesian_path(panda, q0, target, valid, edge_step=step).status == "blocked"  # per state too


# ---------------------------------------------------------------------- a real Panda scene


def top_down(position, yaw: float = 0.0) -> np.ndarray:
    """tcp pose at ``position``, tool z pointing down, turned by ``yaw`` about the vertical."""
    c, s = math.cos(yaw), math.sin(yaw)
    t = np.eye(4)
    t[:3, :3] = [[c, s, 0.0], [s, -c, 0.0], [0.0, 0.0, -1.0]]
    t[:3, 3] = position
    return t


@pytest.fixture(scope="module")
def table_rack():
    """A Panda on a table beside a four-legged rack, a 5 cm cube on the table whose
    pre-grasp the straight line from PANDA_HOME cannot reach (the hand hits the rack)."""
    from tamp.geometry.collision import CollisionWorld
    from tamp.geometry.robot import RobotModel
    from tamp.geometry.scene import Body, Box, Compound, Robot, Scene
    from tamp.geometry.transforms import Pose

    top, leg = 0.30, 0.02
    legs = tuple((Box((leg, leg, top)), Pose((sx * 0.13, sy * 0.23, top / 2))) for sx in (-1, 1) for sy in (-1, 1))
    bodies = [
        Body("table", Box((1.6, 1.6, 0.05)), Pose((0.3, 0.0, -0.025)), movable=False),
        Body(
            "rack",
            Compound(((Box((0.3, 0.5, 0.02)), Pose((0.0, 0.0, top + 0.01))), *legs)),
            Pose((0.55, 0.3, 0.0)),
            movable=False,
        ),
        Body("cube", Box((0.05, 0.05, 0.05)), Pose((0.35, 0.05, 0.025))),
    ]
    scene = Scene(robot=Robot(), bodies={b.name: b for b in bodies})
    robot = RobotModel.load()
    return robot, CollisionWorld(robot, scene), scene


def contact_text(world):
    def explain(q):
        contact = world.check(q)
        return f"{contact.a} with {contact.b}" if contact is not None else None

    return explain


def test_panda_home_to_pregrasp_around_the_rack(table_rack):
    from tamp.geometry.ik import solve_ik
    from tamp.geometry.scene import PANDA_HOME

    robot, world, scene = table_rack
    home = np.array(PANDA_HOME)
    pregrasp = top_down(np.array(scene.body("cube").pose.position) + [0.0, 0.0, 0.10])
    goal = solve_ik(robot, pregrasp, seed_q=home, rng=np.random.default_rng(0))
    assert goal is not None and world.valid(goal)
    line = interpolate(np.stack([home, goal]), 0.05)
    assert not world.check_batch(line).all()  # the straight line is blocked: OMPL must plan

    result = plan_motion(
        world.valid, home, goal, robot.lower, robot.upper, seed=0, valid_batch=world.check_batch, explain=contact_text(world)
    )
    assert result.status == "solved", result.reason
    assert not result.straight_line
    assert all(world.valid(q) for q in result.path)
    assert np.abs(np.diff(result.path, axis=0)).max() <= 0.05 + 1e-12
    np.testing.assert_allclose(robot.tcp(result.path[-1])[:3, 3], pregrasp[:3, 3], atol=1e-3)

    # The same query with a per-state checker only (OMPL's own motion validator).
    plain = plan_motion(world.valid, home, goal, robot.lower, robot.upper, seed=0)
    assert plain.status == "solved" and all(world.valid(q) for q in plain.path)

    # A goal inside the rack's top is reported with the contact.
    inside = solve_ik(robot, top_down([0.55, 0.3, 0.31]), seed_q=home, rng=np.random.default_rng(0))
    assert inside is not None
    bad = plan_motion(world.valid, home, inside, robot.lower, robot.upper, explain=contact_text(world))
    assert bad.status == "goal-invalid"
    assert bad.reason.startswith("goal configuration in collision: ") and "rack" in bad.reason


def test_panda_cartesian_approach_to_the_grasp(table_rack):
    from tamp.geometry.ik import solve_ik
    from tamp.geometry.scene import PANDA_HOME

    robot, world, scene = table_rack
    grasp = top_down(scene.body("cube").pose.position)
    pregrasp = grasp.copy()
    pregrasp[2, 3] += 0.10
    q_pre = solve_ik(robot, pregrasp, seed_q=np.array(PANDA_HOME), rng=np.random.default_rng(0))
    assert q_pre is not None

    result = cartesian_path(robot, q_pre, grasp, world.valid, explain=contact_text(world))
    assert result.status == "solved", result.reason
    assert all(world.valid(q) for q in result.path)
    assert np.abs(np.diff(result.path, axis=0)).max() <= 0.05
    start = robot.tcp(q_pre)[:3, 3]
    for q in result.path:  # on the vertical line through the cube, within 5 mm
        assert np.linalg.norm(robot.tcp(q)[:2, 3] - start[:2]) < 0.005
    np.testing.assert_allclose(robot.tcp(result.path[-1])[:3, 3], grasp[:3, 3], atol=1e-3)

    # 5 cm deeper the hand meets the cube's top: blocked, with where and what.
    deeper = grasp.copy()
    deeper[2, 3] -= 0.05
    blocked = cartesian_path(robot, q_pre, deeper, world.valid, explain=contact_text(world))
    assert blocked.status == "blocked" and blocked.path is None
    assert blocked.reason.startswith("Cartesian path blocked at ") and blocked.reason.endswith("with cube")


# ---------------------------------------------------------------------- the benchmark's baseline


def test_benchmark_birrt_baseline_plans_valid_paths():
    """The pybullet-planning-style BiRRT of benchmarks/geometry_motion.py, on the box world."""
    # imported here: the process-exit test imports this module in a subprocess without tests/ on its path
    from conftest import load_benchmark

    bench = load_benchmark("geometry_motion")

    birrt = bench.BiRRT(lambda q: not box_valid(q), LOWER, UPPER, np.random.default_rng(0))
    beside_a, beside_b = START.copy(), GOAL.copy()
    beside_a[1] = beside_b[1] = 2.5  # past the wall's edge: the direct path is free
    free = birrt.plan(beside_a, beside_b, max_time=1.0)
    assert free is not None and len(free) == int(np.linalg.norm((beside_b - beside_a) / 0.05)) + 2
    around = birrt.plan(START, GOAL, max_time=5.0)
    assert around is not None
    path = np.asarray(around)
    np.testing.assert_array_equal(path[0], START)
    np.testing.assert_array_equal(path[-1], GOAL)
    assert all(box_valid(q) for q in path)
    assert np.abs(np.diff(path, axis=0)).max() <= 0.05 + 1e-12
    assert birrt.plan(np.zeros(DOF), GOAL, max_time=1.0) is None  # start in collision
