"""LearnedPolicy in real physics: the safety layer's fallbacks, and use_learned's swap of the registry."""

from __future__ import annotations

import numpy as np
import pytest
import torch

import tamp
from tamp.execute.interfaces import POLICIES, Hooks
from tamp.learned.skills.model import LearnedSkills, Normaliser
from tamp.learned.skills.policy import LearnedPolicy, use_learned

from .conftest import BLOCKS

torch.set_num_threads(1)


@pytest.fixture(scope="module")
def learned(demos, tmp_path_factory):
    from tamp.learned.skills.train import train_skills

    out = tmp_path_factory.mktemp("policy_skills")
    train_skills(BLOCKS, demos[0], epochs=2, out=out, seed=0)
    return LearnedSkills.load(out)


def _run_first_pick(policy, seed: int = 1001, termination=None):
    from tamp.deadline import Deadline
    from tamp.execute.motion import MotionPlanner
    from tamp.execute.observe import observe
    from tamp.execute.physics import PhysicsWorld
    from tamp.execute.policies import termination_for

    domain = tamp.load_domain(str(BLOCKS / "domain.pddl"))
    problem = tamp.load_problem(str(BLOCKS / "problems" / "tower3.pddl"), domain, seed=seed)
    plan = tamp.plan(problem, planner="bfs", seed=seed, time_limit=60)
    step = plan.steps[0]
    with PhysicsWorld(problem.initial_scene, seed=seed) as world:
        scene, _ = observe(problem, world)
        motion = MotionPlanner(problem.initial_scene, seed).next_motion(scene, plan.steps, Deadline.after(30))
        f_t = termination if termination is not None else termination_for(step.skill)
        run = policy.execute(world, step, motion.record, f_t, Hooks())
        return run, world.held, step


def test_unsafe_targets_fall_back_to_the_planned_motion(learned):
    # A network whose every target is 1 rad away: the jump bound rejects all, the planned motion runs.
    far = LearnedSkills(learned.root, learned.metadata, dict(learned.models))
    pick = far.models["pick"]
    far.models["pick"] = type(pick)(pick.skill, pick.input_size, pick.policy, pick.termination, pick.x_norm,
                                     Normaliser(np.ones(7, np.float32), np.full(7, 1e-6, np.float32)))
    run, held, step = _run_first_pick(LearnedPolicy(far))
    assert run.ok and held == step.args[0]
    d = run.details
    assert d["learned_ticks"] == 0 and d["fallbacks"] == d["fallback_jump"] > 100


def test_learned_policy_runs_with_counted_fallbacks(learned):
    run, _, _ = _run_first_pick(LearnedPolicy(learned))
    d = run.details
    assert d["learned_ticks"] + d["fallbacks"] > 100
    assert d["fallbacks"] == sum(d[f"fallback_{why}"] for why in ("limits", "jump", "collision", "settle"))


def test_collision_is_unsafe(learned):
    from tamp.geometry.collision import CollisionWorld
    from tamp.geometry.robot import RobotModel
    from tamp.learned.skills.policy import _LearnedRun

    domain = tamp.load_domain(str(BLOCKS / "domain.pddl"))
    scene = tamp.load_problem(str(BLOCKS / "problems" / "tower3.pddl"), domain, seed=1001).initial_scene
    robot = RobotModel.load()
    checker = CollisionWorld(robot, scene)
    rng = np.random.default_rng(0)
    q = next(q for q in robot.sample(rng, 200) if checker.check(q) is not None)
    run = _LearnedRun.__new__(_LearnedRun)
    run.max_step = 0.02
    assert run.unsafe(q, q, checker) == "collision"
    assert run.unsafe(np.asarray(scene.robot.q), np.asarray(scene.robot.q), checker) is None


def test_use_learned_swaps_and_restores(learned):
    before = POLICIES.get("pick")
    with use_learned(learned):
        assert isinstance(POLICIES.get("pick")(), LearnedPolicy)
        assert POLICIES.get("place") is before  # not trained: untouched
    assert POLICIES.get("pick") is before and POLICIES.get("stack") is before
    with pytest.raises(tamp.TampError, match="no learned model for skill push"):
        with use_learned(learned, ["push"]):
            pass


def test_learned_termination_decides_only_the_last_segment_and_counts_its_calls(learned):
    from tamp.execute.interfaces import TERMINATIONS, Termination
    from tamp.execute.policies import PlannedMotion
    from tamp.learned.skills.termination import LearnedTermination

    pick = learned.skill("pick")
    # always "ended": the last segment ends at its first tick, before the hand-written f_T would
    early = LearnedTermination(pick, 2, threshold=0.0)
    run, held, step = _run_first_pick(PlannedMotion(), termination=early)
    d = run.details
    assert run.ok and held == step.args[0]  # the grasp (hand-written) happened; only the end came early
    assert d["learned_ft_ticks"] == 1 and d["learned_ft_ended"] == 1 and d["learned_ft_early"] == 1
    assert d["learned_ft_early_error"] > 0.015  # the arm was not yet at the last waypoint
    # never "ended": the hand-written timeout ends the skill, a failure, not a hang
    never = LearnedTermination(pick, 2, threshold=2.0)
    run, _, _ = _run_first_pick(PlannedMotion(), termination=never)
    assert not run.ok and run.termination == Termination.TIMEOUT
    assert run.details["learned_ft_ended"] == 0 and run.details["learned_ft_late_ticks"] > 0
    with use_learned(learned, policy=False, termination=True):
        assert isinstance(TERMINATIONS.get("pick")(), LearnedTermination)
        assert POLICIES.get("pick")().name != "learned"
    assert not isinstance(TERMINATIONS.get("pick")(), LearnedTermination)


def test_execute_reports_the_learned_counts_in_its_trace(learned):
    domain = tamp.load_domain(str(BLOCKS / "domain.pddl"))
    problem = tamp.load_problem(str(BLOCKS / "problems" / "tower3.pddl"), domain, seed=1002)
    with use_learned(learned, termination=True):
        result = tamp.execute(problem, "bfs", seed=1002, time_limit=120)
    skills = [e for e in result.trace if e.event == "skill"]
    assert skills and all("learned_ticks" in e.learned and "learned_ft_ticks" in e.learned for e in skills)
    assert all(e.learned["learned_ticks"] + e.learned["fallbacks"] > 0 for e in skills)
    traced = [e for e in result.to_dict()["trace"] if e.get("event") == "skill"]
    assert traced and "learned_ft_ended" in traced[0]["learned"]


@pytest.mark.parametrize("domain, skills", [("blocks", ["pick", "stack"]), ("tableenv", ["pick", "place"])])
def test_the_committed_checkpoints_load_for_their_domain(domain, skills):
    from tamp.learned.skills.model import feature_size

    root = BLOCKS.parent / domain / "learned" / "skills"
    learned = LearnedSkills.load(root)
    assert sorted(learned.models) == skills
    k = int(learned.metadata["max_arguments"])
    assert all(learned.skill(s).input_size == feature_size(k) for s in skills)
    assert sum(f.stat().st_size for f in root.iterdir()) < 1_000_000  # small enough to commit
    for s in skills:
        assert learned.metadata["metrics"][s]["termination_accuracy"] >= 0.95
