"""Fault specs and the seeded injector (issue 9 part B).

The spec tests need no physics; the injector tests act on a real PyBullet world built
from tower3's scene, with the motion of its first skill verified from that scene.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

import tamp
from tamp.errors import TampError
from tamp.execute.faults import FAULT_KINDS, Faults, FaultSpec
from tamp.execute.motion import MotionPlanner
from tamp.plan import Step

BLOCKS = Path(__file__).resolve().parents[2] / "domains" / "blocks"


def test_spec_parses_every_kind_and_a_limit():
    spec = FaultSpec.parse("displace=0.3, drop=0.2,slip=0.1,intruder=0.1,noise=0.005,limit=2")
    assert spec.values == {"displace": 0.3, "drop": 0.2, "slip": 0.1, "intruder": 0.1, "noise": 0.005}
    assert spec.limit == 2
    assert FaultSpec.parse(str(spec)) == spec
    assert not FaultSpec.parse(None) and not FaultSpec.parse("") and not FaultSpec.parse("drop=0")
    assert set(FAULT_KINDS.names()) >= {"displace", "drop", "slip", "intruder", "noise"}


@pytest.mark.parametrize(
    "text, named, why",
    [
        ("drop=0.2,bogus=0.1", "bogus=0.1", "unknown fault kind 'bogus'"),
        ("drop=lots", "drop=lots", "is not a number"),
        ("slip=1.5", "slip=1.5", "probability in [0, 1]"),
        ("noise=-0.01", "noise=-0.01", "std dev"),
        ("displace", "displace", "KIND=VALUE"),
        ("drop=0.1,drop=0.2", "drop=0.2", "given twice"),
        ("limit=1.5", "limit=1.5", "whole number"),
        ("dorp=0.1", "dorp=0.1", "did you mean 'drop'"),
    ],
)
def test_a_bad_spec_names_the_offending_item(text, named, why):
    with pytest.raises(TampError) as err:
        FaultSpec.parse(text)
    assert f"'{named}'" in err.value.message and why in err.value.message
    assert "\n" not in str(err.value)


@pytest.fixture(scope="module")
def tower3():
    problem = tamp.load_problem(BLOCKS / "problems" / "tower3.pddl", BLOCKS / "domain.pddl", seed=0)
    steps = [Step("pick", ("green",)), Step("stack", ("green", "blue"))]
    scene = problem.initial_scene
    motion = MotionPlanner(scene, 0).next_motion(scene, steps, tamp.deadline.Deadline.after(30))
    assert motion.ok, motion.reason
    return problem, steps, motion


def _displaced(tower3, seed: int) -> tuple[float, list]:
    from tamp.execute.physics import PhysicsWorld

    problem, steps, motion = tower3
    scene = problem.initial_scene
    with PhysicsWorld(scene, seed=seed) as world:
        faults = Faults(FaultSpec.parse("displace=1,drop=1,intruder=1"), seed)
        faults.begin_skill(world, 0, steps[0], motion, scene)
        start = scene.body("green").pose.position[:2]
        moved = float(np.linalg.norm(np.subtract(world.pose("green").position[:2], start)))
    return moved, faults


def test_displace_moves_the_box_to_be_picked_by_several_cm_seeded(tower3):
    moved, faults = _displaced(tower3, seed=3)
    assert 0.03 - 1e-6 <= moved <= 0.06 + 1e-6
    # a pick: displace acts at once; drop waits for something held; intruder needs a place
    assert [(r.kind, r.step, r.body) for r in faults.records] == [("displace", 0, "green")]
    assert [k.name for k in faults.armed] == []
    again, _ = _displaced(tower3, seed=3)
    other, _ = _displaced(tower3, seed=4)
    assert again == moved and other != moved


def test_limit_caps_the_faults_and_noise_is_recorded_once(tower3):
    from tamp.execute.physics import PhysicsWorld

    problem, steps, motion = tower3
    with PhysicsWorld(problem.initial_scene, seed=0) as world:
        faults = Faults(FaultSpec.parse("displace=1,noise=0.01,limit=1"), 0)
        faults.begin_skill(world, 0, steps[0], motion, problem.initial_scene)
        faults.begin_skill(world, 1, steps[0], motion, world.observe())
        assert [r.kind for r in faults.records] == ["displace"]
        noisy = Faults(FaultSpec.parse("noise=0.01"), 0)
        noisy.begin_skill(world, 0, steps[0], motion, problem.initial_scene)
        noisy.begin_skill(world, 1, steps[0], motion, problem.initial_scene)
        assert [r.kind for r in noisy.records] == ["noise"]
        q = [0.1] * 7
        assert noisy.arm_target(q) != q  # a moving reference is tracked with noise
        assert noisy.arm_target(q) == q  # a reference at rest exactly


def test_an_unrecoverable_fault_ends_with_a_reason_not_a_hang():
    """A block knocked off the table (onto the floor, out of every plan) ends the run as
    failed, with the planner's reason and the fault recorded as not recovered."""
    from tamp.execute.faults import FaultKind, register_fault
    from tamp.execute.result import ExecutionStatus
    from tamp.geometry.transforms import Pose

    if "knock-off-test" not in FAULT_KINDS:

        @register_fault
        class KnockOff(FaultKind):
            name = "knock-off-test"

            def eligible(self, skill):
                return skill.picked() is not None

            def start(self, fx, world, skill):
                world.set_body_pose(skill.picked(), Pose((1.6, 1.6, 0.3), (0.0, 0.0, 0.0, 1.0)))  # past the table's edge
                return fx.record(self.name, skill.picked(), "knocked off the table")

    problem = tamp.load_problem(BLOCKS / "problems" / "tower3.pddl", BLOCKS / "domain.pddl", seed=0)
    result = tamp.execute(problem, faults="knock-off-test=1,limit=1", plan_time_limit=5, time_limit=60)
    assert not result.success and result.status in (ExecutionStatus.NO_PLAN, ExecutionStatus.NO_APPLICABLE_SKILL)
    assert result.reason and "\n" not in result.reason
    assert [(f.kind, f.recovered) for f in result.faults] == [("knock-off-test", False)]
    assert result.wall_time < 60
