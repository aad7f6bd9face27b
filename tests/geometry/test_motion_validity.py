"""Property: every returned trajectory is collision-free between its waypoints, not only at them.

Each edge of a returned path is interpolated so that no joint moves more than
:data:`ORACLE_STEP` rad between states, and every state is checked with the scene's
``CollisionWorld`` (held object included). The interpolation is written out here, not
taken from ``tamp.geometry.motion``, so the check does not share the planner's code.

Queries: the motion benchmark's 100 (``benchmarks/geometry_motion.py``'s generator), and
every shipped TableEnv task on 10 seeds through ``tamp.plan``, each segment checked in the
scene it was planned in, rebuilt from the plan's replay data. The 60 plans are the
expensive part (about 25 s on a busy 2-core machine). The same plans also pin how much
search verification needs (parameter samples, deterministic per seed), and an
out-of-reach box must not cost backtracking into the steps before it.
"""

from __future__ import annotations

import math
from dataclasses import replace
from pathlib import Path

import numpy as np
import pytest
from conftest import load_benchmark

import tamp
from tamp.geometry.collision import PYBULLET_MARGIN, CollisionWorld
from tamp.geometry.motion import plan_motion
from tamp.geometry.robot import RobotModel
from tamp.geometry.scene import Scene
from tamp.geometry.transforms import Pose
from tamp.verify.replay import scene_from_data

ROOT = Path(__file__).resolve().parents[2]
TABLEENV = ROOT / "domains" / "tableenv"
TASKS = sorted(p.stem for p in (TABLEENV / "problems").glob("*.pddl"))
SEEDS = range(10)
ORACLE_STEP = 0.005  # rad, per joint


def dense_states(path: np.ndarray, step: float = ORACLE_STEP) -> np.ndarray:
    """Every waypoint, and between consecutive ones equal steps of at most ``step`` per joint."""
    out = [path[:1]]
    for a, b in zip(path[:-1], path[1:]):
        n = max(1, math.ceil(float(np.max(np.abs(b - a))) / step - 1e-9))
        out.append(a + (np.arange(1, n + 1)[:, None] / n) * (b - a))
    return np.concatenate(out)


def first_contact(world: CollisionWorld, path: np.ndarray) -> str | None:
    """The first contact along the densely interpolated ``path``, in words, or None."""
    states = dense_states(np.asarray(path, dtype=float))
    free = world.check_batch(states)
    if free.all():
        return None
    k = int(np.flatnonzero(~free)[0])
    contact = world.check(states[k])
    return f"{contact.a} with {contact.b} at interpolated state {k} of {len(states)}"


# ---------------------------------------------------------------------- the motion benchmark


@pytest.fixture(scope="module")
def benchmark_queries():
    bench = load_benchmark("geometry_motion")
    scene = bench.build_tableenv_like_scene()
    robot = RobotModel.load(scene.robot.urdf, scene.robot.base)
    world = CollisionWorld(robot, scene, padding=PYBULLET_MARGIN)  # as the benchmark plans
    queries, _ = bench.make_queries(scene, robot, world, 100, 0)
    return robot, world, queries


def test_the_oracle_finds_a_collision_between_free_waypoints(benchmark_queries):
    """A blocked query's straight line, as two free waypoints: the oracle must reject it."""
    _, world, queries = benchmark_queries
    blocked = next(q for q in queries if q.blocked)
    assert world.valid(blocked.start) and world.valid(blocked.goal)
    assert first_contact(world, np.stack([blocked.start, blocked.goal])) is not None


def test_benchmark_motions_are_free_between_waypoints(benchmark_queries):
    robot, world, queries = benchmark_queries
    assert sum(q.blocked for q in queries) >= 30  # the planner, not only the straight line, is exercised
    bad = []
    for i, q in enumerate(queries):
        result = plan_motion(world.valid, q.start, q.goal, robot.lower, robot.upper, seed=i, valid_batch=world.check_batch)
        assert result.solved, f"query {i}: {result.reason}"
        contact = first_contact(world, result.path)
        if contact is not None:
            bad.append(f"query {i} ({'blocked' if q.blocked else 'straight'}): {contact}")
    assert not bad, "\n".join(bad)


# ---------------------------------------------------------------------- TableEnv plans


def segment_scene(steps: list[dict], i: int, k: int, final: dict, robot: dict) -> Scene:
    """The scene segment ``k`` of step ``i`` moves in: the step's start scene up to and
    including its approach, the step's end scene after it (the object is grasped,
    released or slid by then), and for a pull or push the start scene without the box
    that moves with the hook."""
    step = steps[i]
    segment = step["segments"][k]
    approach = [s["kind"] for s in step["segments"]].index("approach")
    before = scene_from_data(step["scene"], robot)
    after = scene_from_data(steps[i + 1]["scene"] if i + 1 < len(steps) else final, robot)
    if segment["pushed"] is not None:
        return replace(before, bodies={n: b for n, b in before.bodies.items() if n != segment["pushed"]})
    return before if k <= approach else after


@pytest.fixture(scope="module")
def tableenv_plans() -> dict[tuple[str, int], tamp.Plan]:
    """Every TableEnv task on every seed, planned once for the tests below."""
    domain = tamp.load_domain(TABLEENV / "domain.pddl")
    plans = {}
    for task in TASKS:
        for seed in SEEDS:
            problem = tamp.load_problem(TABLEENV / "problems" / f"{task}.pddl", domain, seed=seed)
            plans[task, seed] = tamp.plan(problem, "bfs", seed=seed)
    return plans


def test_every_tableenv_task_is_shipped_and_planned(tableenv_plans):
    assert len(TASKS) == 6
    unsolved = [f"{t} seed {s}: {p.reason}" for (t, s), p in tableenv_plans.items() if not p.solved]
    assert not unsolved, "\n".join(unsolved)


@pytest.mark.parametrize("task", TASKS)
def test_tableenv_trajectories_are_free_between_waypoints(tableenv_plans, task):
    bad = []
    world = None
    for seed in SEEDS:
        plan = tableenv_plans[task, seed]
        if not plan.solved:
            continue  # reported by the test above
        geometry = plan.geometry
        steps = geometry["steps"]
        for i, step in enumerate(steps):
            for k, segment in enumerate(step["segments"]):
                scene = segment_scene(steps, i, k, geometry["final_scene"], geometry["robot"])
                assert (scene.held.body if scene.held else None) == segment["held"], (seed, step["step"], segment["kind"])
                if world is None:
                    world = CollisionWorld(RobotModel.load(scene.robot.urdf, scene.robot.base), scene)
                else:
                    world.set_scene(scene)
                contact = first_contact(world, np.array(segment["waypoints"]))
                if contact is not None:
                    bad.append(f"seed {seed} {step['step']} {segment['kind']}: {contact}")
    assert not bad, "\n".join(bad)


def test_slid_boxes_hit_nothing_on_their_way(tableenv_plans):
    """A pulled or pushed box moves with the hook (its xy follows the tcp's from the slide's
    start): at every waypoint it touches nothing but the table and the hook."""
    checked, bad = 0, []
    world = robot = None
    for (task, seed), plan in tableenv_plans.items():
        if not plan.solved:
            continue
        geometry = plan.geometry
        for step in geometry["steps"]:
            for segment in step["segments"]:
                box = segment["pushed"]
                if box is None:
                    continue
                scene = scene_from_data(step["scene"], geometry["robot"])
                if world is None:
                    robot = RobotModel.load(scene.robot.urdf, scene.robot.base)
                    world = CollisionWorld(robot, scene)
                path = np.array(segment["waypoints"])
                start = scene.body(box).pose
                for q in path:
                    shift = robot.tcp(q)[:2, 3] - robot.tcp(path[0])[:2, 3]
                    x, y, z = start.position
                    moved = scene.with_pose(box, Pose((x + shift[0], y + shift[1], z), start.quat))
                    world.set_scene(moved.with_q(q))
                    hits = [b for b in world.body_contacts(box) if b not in ("table", segment["held"])]
                    if hits:
                        bad.append(f"{task} seed {seed} {step['step']}: {box} with {hits[0]}")
                        break
                checked += 1
                slid, slid_scene, slid_start = box, scene, start
    assert checked >= 20  # task 2 pushes and task 4 pulls, on every seed
    assert not bad, "\n".join(bad)
    # The check can fail: the last box, moved onto a leg of the rack (TableEnv's leg at (0.1, 0.19)).
    rack = slid_scene.body("rack").pose.position
    on_leg = Pose((rack[0] + 0.1, rack[1] + 0.19, slid_start.position[2]), slid_start.quat)
    world.set_scene(slid_scene.with_pose(slid, on_leg))
    assert "rack" in world.body_contacts(slid)


# ---------------------------------------------------------------------- search effort


def test_tableenv_plans_need_few_parameter_samples(tableenv_plans):
    """Deterministic per seed (a time bound would be noisy). Before placements were ordered
    by clearance and independent failures cut backtracking, task 2 took up to 605 samples
    and task 4 about 130 on every seed."""
    heavy = {key: p.stats["geometry"]["samples"] for key, p in tableenv_plans.items() if p.stats["geometry"]["samples"] > 100}
    assert not heavy, heavy


def test_an_unmoved_box_out_of_reach_fails_without_backtracking():
    from tamp.plan import Step
    from tamp.verify.context import GeometryContext
    from tamp.verify.verifier import verify

    domain = tamp.load_domain(TABLEENV / "domain.pddl")
    problem = tamp.load_problem(TABLEENV / "problems" / "task4-out-of-reach.pddl", domain, seed=0)
    scene = problem.initial_scene
    steps = [Step("pick", ("hook",)), Step("place", ("hook", "table")), Step("pick", ("red",)), Step("place", ("red", "rack"))]
    ctx = GeometryContext(scene, seed=0)
    result = verify(ctx, scene, steps)
    assert not result.ok and result.failed_step == 2
    assert result.reason == "no IK solution for the pre-grasp above red"
    # One sample for each of the first two steps, then each of red's four grasps once:
    # no other hook grasp or placement is tried, since none can bring red into reach.
    assert result.samples <= 2 + 4 + 2, result.samples


def test_never_placeable_holds_at_every_yaw():
    """The hook (30 cm) fits the rack's 22 x 40 cm top at no yaw; a 5 cm box fits it."""
    from skills.grasping import never_placeable, placements
    from tamp.geometry.transforms import rpy_to_quat

    domain = tamp.load_domain(TABLEENV / "domain.pddl")
    scene = tamp.load_problem(TABLEENV / "problems" / "task4-out-of-reach.pddl", domain, seed=0).initial_scene
    assert never_placeable(scene, "hook", "rack") and not never_placeable(scene, "red", "rack")
    rng = np.random.default_rng(0)
    hook = scene.body("hook").pose
    for yaw in np.linspace(0.0, np.pi, 37):  # placements agrees at every yaw the hook could be held at
        turned = scene.with_pose("hook", Pose(hook.position, rpy_to_quat(0.0, 0.0, float(yaw))))
        assert placements(turned, "hook", "rack", rng, 4) == []
    assert placements(scene, "red", "rack", rng, 4)
