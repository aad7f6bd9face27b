"""Plans executed under physics: PyBullet dynamics, joint motors, grasping by finger contact.

Nothing here teleports a box: a pick closes the fingers on it, a push moves it by the
hook's contact. Success is judged by the predicate classifiers on ``world.observe()``.
``-s`` prints the measured real-time factors, grasp slip and push/pull errors.
"""

from __future__ import annotations

import time

import numpy as np
import pytest

from predicates.reach import inworkspace
from tamp.execute.control import JointTrajectory
from tamp.execute.interfaces import Hooks, Termination
from tamp.execute.physics import PhysicsWorld
from tamp.execute.policies import SKILL_NAMES, SPEED, PlannedMotion, SegmentTermination, policy_for, termination_for
from tamp.geometry.initial_state import initial_atoms
from tamp.geometry.transforms import Pose
from tamp.verify.replay import scene_from_data

from .conftest import run_steps

SLID_TOLERANCE = 0.01  # m: the flush head slides a box within a few mm of its planned pose (measured: 0-4 mm)
PLACED_TOLERANCE = 0.01  # m: a placed box sits where the plan put it, give or take the grasp's offset


def atoms(problem, world: PhysicsWorld) -> set[str]:
    return {str(a) for a in initial_atoms(problem, world.observe())}


def report(label: str, world: PhysicsWorld, wall: float, runs) -> None:
    slip = max(r.details.get("slip_max", 0.0) for r in runs)
    print(f"\n{label}: {world.time:.1f} s simulated in {wall:.2f} s: real-time factor {world.real_time_factor:.1f}x "
          f"stepping, {world.time / wall:.1f}x with control; largest slip in the hand {slip * 1e3:.2f} mm")  # fmt: skip


def planned_pose(step_record: dict) -> np.ndarray:
    """Where the slide segment of a push/pull record moves its box (x, y)."""
    (slide,) = [s for s in step_record["segments"] if s["pushed"]]
    return np.asarray(slide["contact"]["poses"][-1][:2])


def test_every_skill_has_a_policy_and_a_termination():
    for name in SKILL_NAMES:
        assert isinstance(policy_for(name), PlannedMotion)
        assert isinstance(termination_for(name), SegmentTermination)


@pytest.mark.parametrize("weld", [True, False], ids=["weld", "friction"])
def test_pick_and_place_puts_every_box_on_the_rack(tableenv, weld):
    planned = tableenv("task1-all-on-rack")
    with PhysicsWorld(planned.problem.initial_scene, weld=weld) as world:
        start = time.perf_counter()
        execution = run_steps(world, planned)
        wall = time.perf_counter() - start
        assert execution.ok, [r.reason for r in execution.runs]
        assert {"(on red rack)", "(on green rack)", "(on blue rack)", "(handempty)"} <= atoms(planned.problem, world)
        final = scene_from_data(planned.plan.geometry["final_scene"], planned.plan.geometry["robot"])
        for box in ("red", "green", "blue"):
            error = np.linalg.norm(np.subtract(world.pose(box).position, final.body(box).pose.position))
            assert error < PLACED_TOLERANCE, (box, error)
        report(f"task1 pick and place ({'weld' if weld else 'friction'} grasp)", world, wall, execution.runs)
        for run in execution.runs:
            assert run.termination == Termination.REACHED and run.trajectory and run.sim_time > 0
            if run.details.get("grasp_error") is not None:
                print(f"  grasp made {run.details['grasp_error'] * 1e3:.1f} mm off the planned one")


def test_the_observed_scene_holds_the_picked_box(tableenv):
    planned = tableenv("task1-all-on-rack")
    with PhysicsWorld(planned.problem.initial_scene) as world:
        assert run_steps(world, planned, indices={0}).ok
        assert world.held == "red"
        observed = world.observe()
        assert observed.held is not None and observed.held.body == "red"
        facts = atoms(planned.problem, world)
        assert "(inhand red)" in facts and "(handempty)" not in facts and "(on red table)" not in facts


def test_push_moves_the_box_under_the_rack_by_contact(tableenv):
    planned = tableenv("task2-table-then-under")
    index, step, record = planned.motion("push")
    with PhysicsWorld(planned.problem.initial_scene) as world:
        start = time.perf_counter()
        execution = run_steps(world, planned)
        wall = time.perf_counter() - start
        assert execution.ok, [r.reason for r in execution.runs]
        push = execution.runs[index]
        error = float(np.linalg.norm(np.asarray(world.pose("cyan").position[:2]) - planned_pose(record)))
        report("task2 with the push", world, wall, execution.runs)
        moved, ticks = push.details["pushed_displacement"], push.details["contact_ticks"]
        print(f"  push moved cyan {moved:.3f} m, {error * 1e3:.1f} mm off the plan; hook on box for {ticks} ticks")
        assert push.details["contact_ticks"] > 0
        assert error < SLID_TOLERANCE
        assert "(under cyan rack)" in atoms(planned.problem, world)


def test_pull_brings_the_box_into_the_workspace_by_contact(tableenv):
    planned = tableenv("task4-out-of-reach")
    index, step, record = planned.motion("pull")
    box = step.args[0]
    with PhysicsWorld(planned.problem.initial_scene) as world:
        assert not inworkspace(world.observe(), box)  # the domain does not use it: asked directly
        start = time.perf_counter()
        execution = run_steps(world, planned, indices=set(range(index + 1)))
        assert execution.ok, [r.reason for r in execution.runs]
        pull = execution.runs[index]
        error = float(np.linalg.norm(np.asarray(world.pose(box).position[:2]) - planned_pose(record)))
        moved = pull.details["pushed_displacement"]
        print(f"\ntask4 pull moved {box} {moved:.3f} m, {error * 1e3:.1f} mm from the planned pose")
        assert pull.details["contact_ticks"] > 0 and error < SLID_TOLERANCE
        assert inworkspace(world.observe(), box)
        # and the rest of the plan (put the hook down, pick the pulled box, put it on the rack)
        rest = run_steps(world, planned, indices=set(range(index + 1, len(planned.plan))))
        wall = time.perf_counter() - start
        assert rest.ok, [r.reason for r in rest.runs]
        assert f"(on {box} rack)" in atoms(planned.problem, world)
        report("task4 with the pull", world, wall, execution.runs + rest.runs)


def test_a_push_that_misses_the_box_leaves_it_where_it_is(tableenv):
    """The contact test: the push's motion unchanged, the box moved aside before it. Were the
    box moved with the hook (as in the kinematic replay), it would still end under the rack."""
    planned = tableenv("task2-table-then-under")
    index, step, record = planned.motion("push")
    scene = scene_from_data(record["scene"], planned.plan.geometry["robot"])
    goal = planned_pose(record)
    start = np.asarray(scene.body("cyan").pose.position[:2])
    along = (goal - start) / np.linalg.norm(goal - start)
    aside = np.array([-along[1], along[0]]) * 0.15  # beyond the hook head's far end, away from the hand
    with PhysicsWorld(scene) as world:
        assert world.held == "hook"
        x, y, z = scene.body("cyan").pose.position
        world.set_body_pose("cyan", Pose((x + aside[0], y + aside[1], z), scene.body("cyan").pose.quat))
        world.step(24)
        before = np.asarray(world.pose("cyan").position)
        run = policy_for("push").execute(world, step, record, termination_for("push"), Hooks())
        moved = float(np.linalg.norm(np.asarray(world.pose("cyan").position) - before))
        print(f"\nmissed push: cyan moved {moved * 1e3:.2f} mm, hook on box for {run.details['contact_ticks']} ticks")
        assert run.ok, run.reason  # the arm did what it was told
        assert run.details["contact_ticks"] == 0 and moved < 2e-3
        assert "(under cyan rack)" not in atoms(planned.problem, world)


def test_a_grasp_closing_on_nothing_fails_with_a_reason(tableenv):
    planned = tableenv("task1-all-on-rack")
    scene = planned.problem.initial_scene
    with PhysicsWorld(scene) as world:
        x, y, z = scene.body("red").pose.position
        world.set_body_pose("red", Pose((x, y + 0.25, z), scene.body("red").pose.quat))  # gone from under the hand
        run = policy_for("pick").execute(world, planned.plan.steps[0], planned.plan.geometry["steps"][0],
                                         termination_for("pick"), Hooks())  # fmt: skip
        assert not run.ok and run.termination == Termination.FAILED
        assert "closed on nothing" in run.reason and "red" in run.reason
        assert world.held is None and "(handempty)" in atoms(planned.problem, world)


@pytest.mark.parametrize("distance,kept", [(0.01, True), (0.08, False)])
def test_loosen_slides_the_held_box_or_drops_it(tableenv, distance, kept):
    planned = tableenv("task1-all-on-rack")
    index, step, record = planned.motion("place")
    scene = scene_from_data(record["scene"], planned.plan.geometry["robot"])
    with PhysicsWorld(scene) as world:
        box = world.held
        assert box == step.args[0]
        grasp = np.asarray(world.hand_to_object(box).position)
        assert world.loosen(distance) is kept
        world.step(120)
        if kept:
            assert world.held == box
            shift = np.asarray(world.hand_to_object(box).position) - grasp
            assert abs(shift[2] - distance) < 2e-3  # along the tcp's z: down in the top-down grasp
        else:
            assert world.held is None and world.pose(box).position[2] < scene.body(box).pose.position[2] - 0.05
            run = policy_for("place").execute(world, step, record, termination_for("place"), Hooks())
            assert not run.ok and "fell out" in run.reason


def test_release_drops_the_held_box_onto_the_table(tableenv):
    planned = tableenv("task1-all-on-rack")
    index, step, record = planned.motion("place")
    scene = scene_from_data(record["scene"], planned.plan.geometry["robot"])
    with PhysicsWorld(scene) as world:
        box = world.held
        assert world.release() == box and world.held is None
        world.step(480)
        assert f"(on {box} table)" in atoms(planned.problem, world)


def test_a_block_tower_is_stacked(blocks):
    planned = blocks("tower3")
    with PhysicsWorld(planned.problem.initial_scene) as world:
        execution = run_steps(world, planned)
        assert execution.ok, [r.reason for r in execution.runs]
        assert {"(on red green)", "(on green blue)", "(handempty)"} <= atoms(planned.problem, world)


class Recording(Hooks):
    """Counts what the policy tells its hooks."""

    def __init__(self) -> None:
        self.started: list[str] = []
        self.ticks: dict[str, int] = {}
        self.targets = 0

    def segment_started(self, world, step, segment, index) -> None:
        self.started.append(segment["kind"])

    def tick(self, world, step, segment, elapsed) -> None:
        self.ticks[segment["kind"]] = self.ticks.get(segment["kind"], 0) + 1

    def arm_target(self, q):
        self.targets += 1
        return q


def test_the_policy_calls_its_hooks_for_every_segment_and_target(tableenv):
    planned = tableenv("task1-all-on-rack")
    step, record = planned.plan.steps[0], planned.plan.geometry["steps"][0]
    hooks = Recording()
    with PhysicsWorld(planned.problem.initial_scene) as world:
        run = policy_for("pick").execute(world, step, record, termination_for("pick"), hooks)
    assert run.ok, run.reason
    assert hooks.started == [s["kind"] for s in record["segments"]]  # plan segments only
    assert set(hooks.ticks) == {"transit", "approach", "grasp", "retreat"}  # the grasp phase ticks too
    assert hooks.targets == sum(hooks.ticks.values()) == len(run.trajectory)  # every tick commands a target


def test_a_segment_that_never_ends_times_out(tableenv):
    planned = tableenv("task1-all-on-rack")
    step, record = planned.plan.steps[0], planned.plan.geometry["steps"][0]
    with PhysicsWorld(planned.problem.initial_scene) as world:
        run = policy_for("pick").execute(world, step, record, SegmentTermination(tolerance=0.0), Hooks())
        vmax = [world.velocity[j] for j in world.joints]
    allotted = JointTrajectory.fit(record["segments"][0]["waypoints"], vmax, SPEED["transit"]).duration
    assert not run.ok and run.termination == Termination.TIMEOUT
    assert "transit did not end" in run.reason
    assert run.sim_time > 3 * allotted  # the default f_T waits 3x the segment's allotted time


def test_the_time_parametrisation_keeps_within_the_velocity_limits():
    rng = np.random.default_rng(0)
    path = np.cumsum(rng.normal(0, 0.05, (30, 7)), axis=0)
    vmax = np.array([2.175] * 4 + [2.61] * 3)
    traj = JointTrajectory.fit(path, vmax, 0.3)
    times = np.linspace(0, traj.duration, 2000)
    qs = np.array([traj.at(t)[0] for t in times])
    qds = np.array([traj.at(t)[1] for t in times])
    assert np.allclose(qs[0], path[0]) and np.allclose(qs[-1], path[-1])
    assert np.all(np.abs(qds) <= 0.3 * vmax + 1e-9)
    assert np.allclose(qds[0], 0) and np.allclose(qds[-1], 0)  # from rest to rest
    finite = np.diff(qs, axis=0) / np.diff(times)[:, None]
    assert np.all(np.abs(finite) <= 0.3 * vmax * 1.01)
