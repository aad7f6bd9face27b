"""Task and motion planning end to end: verified plans replayed in PyBullet, failure reasons.

Every returned trajectory is replayed with PyBullet's own contact queries (a backend
independent of tamp's FCL checker), and the final scene must satisfy the goal by the
predicate classifiers.
"""

from __future__ import annotations

import json
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

import tamp
from tamp.geometry.initial_state import initial_atoms
from tamp.geometry.scene import Body, Box
from tamp.geometry.transforms import Pose
from tamp.plan import Step
from tamp.sim.replay import replay
from tamp.sim.world import PyBulletWorld
from tamp.validate import validate
from tamp.verify.context import GeometryContext, VerifyOptions
from tamp.verify.replay import scene_from_data
from tamp.verify.verifier import verify

ROOT = Path(__file__).resolve().parents[2]
BLOCKS = ROOT / "domains" / "blocks"
TABLEENV = ROOT / "domains" / "tableenv"
GRIPPING = {"panda_hand", "panda_leftfinger", "panda_rightfinger"}
TOLERANCE = 2e-3  # PyBullet's margins make touching bodies read as up to ~1 mm deep


def load(family: Path, name: str, seed: int = 0):
    domain = tamp.load_domain(family / "domain.pddl")
    return tamp.load_problem(family / "problems" / f"{name}.pddl", domain, seed=seed)


def replay_collisions(problem, geometry: dict) -> list[str]:
    """Every penetration PyBullet finds while the plan is replayed (robot and carried bodies)."""
    found = []
    with PyBulletWorld(problem.initial_scene) as world:
        mounted = {name for name, body in world.bodies.items() if world.penetrating(world.robot, body, 1e-4, link_a=-1)}
        for frame in replay(world, geometry):
            segment = geometry["steps"][frame.step]["segments"][frame.segment]
            held, pushed = segment["held"], segment["pushed"]
            for name, body in world.bodies.items():
                for link, index in world.links.items():
                    if name == held and link in GRIPPING:
                        continue  # the fingers grip it
                    if index == -1 or (name in mounted and link == "panda_link0"):
                        continue
                    if world.penetrating(world.robot, body, TOLERANCE, link_a=index):
                        found.append(f"step {frame.step + 1} {frame.kind}: {link} with {name}")
                if held is not None and name not in (held, pushed):
                    if world.penetrating(world.bodies[held], body, TOLERANCE):
                        found.append(f"step {frame.step + 1} {frame.kind}: held {held} with {name}")
                if pushed is not None and name not in (pushed, held, "table"):
                    if world.penetrating(world.bodies[pushed], body, TOLERANCE):
                        found.append(f"step {frame.step + 1} {frame.kind}: pushed {pushed} with {name}")
    return sorted(set(found))


def goal_holds_in_final_scene(problem, geometry: dict) -> bool:
    final = scene_from_data(geometry["final_scene"], geometry["robot"])
    atoms = initial_atoms(problem, final)
    # The goal is checked on a copy of the problem whose initial state is the final scene's.
    final_problem = tamp.Problem(problem.name, problem.domain, problem.objects, atoms, problem.goal)
    return validate(final_problem, []).valid


@pytest.mark.parametrize("name,seed", [("tower3", 0), ("tower3", 1), ("tower5", 2)])
def test_block_towers_are_verified_and_replay_without_collision(name, seed):
    problem = load(BLOCKS, name, seed)
    plan = tamp.plan(problem, "bfs", seed=seed)
    assert plan.solved, plan.reason
    assert tamp.validate(problem, plan).valid
    assert plan.geometry is not None and len(plan.geometry["steps"]) == len(plan)
    assert replay_collisions(problem, plan.geometry) == []
    assert goal_holds_in_final_scene(problem, plan.geometry)


def test_out_of_reach_box_needs_the_hook():
    problem = load(TABLEENV, "task4-out-of-reach", 0)
    assert not any(a.predicate == "inworkspace" for a in problem.init)  # reachability is not symbolic
    plan = tamp.plan(problem, "bfs", seed=0)
    assert plan.solved, plan.reason
    steps = [s.skill for s in plan.steps]
    assert steps[0] == "pick" and plan.steps[0].args == ("hook",) and "pull" in steps
    assert plan.stats["geometry"]["candidates_verified"] > 1  # the direct plan was tried and failed
    assert replay_collisions(problem, plan.geometry) == []
    assert goal_holds_in_final_scene(problem, plan.geometry)


def test_push_under_the_rack_with_the_hook():
    problem = load(TABLEENV, "task2-table-then-under", 0)
    plan = tamp.plan(problem, "bfs", seed=0)
    assert plan.solved, plan.reason
    assert plan.steps[-1].skill == "push"
    assert replay_collisions(problem, plan.geometry) == []
    assert goal_holds_in_final_scene(problem, plan.geometry)


def test_same_seed_same_plan_and_trajectories():
    runs = [tamp.plan(load(BLOCKS, "tower3", 3), "bfs", seed=3) for _ in range(2)]
    assert runs[0].steps == runs[1].steps
    a, b = (r.geometry["steps"][0]["segments"][0]["waypoints"] for r in runs)
    assert np.allclose(a, b)


# ---------------------------------------------------------------------- failure reasons


def scene_with(problem, **bodies: Body):
    scene = problem.initial_scene
    return type(scene)(scene.robot, {**scene.bodies, **bodies}, scene.held)


def test_no_ik_is_reported_for_a_block_out_of_reach():
    problem = load(BLOCKS, "tower3", 0)
    far = scene_with(problem, table=Body("table", Box((4.0, 4.0, 0.04)), Pose((0.5, 0, -0.02)), movable=False)).with_pose(
        "red", Pose((1.6, 0.0, 0.025))
    )
    result = verify(GeometryContext(far), far, [Step("pick", ("red",))])
    assert not result.ok and result.failed_step == 0 and result.skill == "(pick red)"
    assert "no IK solution" in result.reason


def test_collision_with_a_named_body_is_reported():
    problem = load(BLOCKS, "tower3", 0)
    green = problem.initial_scene.body("green").pose.position
    lid = Body("lid", Box((0.12, 0.12, 0.02)), Pose((green[0], green[1], 0.085)), movable=False)
    scene = scene_with(problem, lid=lid)
    result = verify(GeometryContext(scene), scene, [Step("pick", ("red",)), Step("stack", ("red", "green"))])
    assert not result.ok and result.failed_step == 1
    assert "lid" in result.reason, result.reason


def test_no_path_within_the_time_limit_is_reported():
    problem = load(BLOCKS, "tower3", 0)
    ctx = GeometryContext(problem.initial_scene, VerifyOptions(motion_time_limit=1e-4, samples_per_step=2))
    red = problem.initial_scene.body("red").pose.position
    # A wall between the arm's start and the block: the straight joint-space line is blocked.
    wall = Body("wall", Box((0.6, 0.02, 0.36)), Pose((0.45, red[1] / 2 - 0.05, 0.18)), movable=False)
    scene = scene_with(problem, wall=wall)
    start = ctx.ik(scene, _tcp_at(0.45, -0.2, 0.2), np.asarray(scene.robot.q))
    assert start is not None
    scene = scene.with_q(start)
    result = verify(ctx, scene, [Step("pick", ("red",))])
    assert not result.ok
    assert "transit to red: no path within 0.0001 s" in result.reason, result.reason


def _tcp_at(x: float, y: float, z: float) -> np.ndarray:
    from skills.grasping import TOP_DOWN

    t = TOP_DOWN.matrix()
    t[:3, 3] = (x, y, z)
    return t


def test_skill_without_implementation_is_an_error():
    domain = tamp.load_domain((BLOCKS / "domain.pddl").read_text().replace("(:skill unstack", "(:skill levitate"))
    problem = tamp.load_problem((BLOCKS / "problems" / "tower3.pddl").read_text(), domain)
    with pytest.raises(tamp.TampError, match="skill levitate has no geometric implementation"):
        verify(GeometryContext(problem.initial_scene), problem.initial_scene, [Step("levitate", ("red", "green"))])


# ---------------------------------------------------------------------- CLI: replay data and rendering


def test_cli_json_has_everything_needed_to_replay(tmp_path):
    out = tmp_path / "plan.json"
    png = tmp_path / "plan.png"
    run = subprocess.run(
        [sys.executable, "-m", "tamp.cli", "plan", BLOCKS / "domain.pddl", BLOCKS / "problems" / "tower3.pddl",
         "--seed", "1", "--json", out, "--render", png],
        capture_output=True, text=True,
    )  # fmt: skip
    assert run.returncode == 0, run.stderr
    data = json.loads(out.read_text())
    geometry = data["geometry"]
    assert geometry["robot"]["urdf"] == "franka_panda/panda.urdf" and len(geometry["robot"]["base"]) == 7
    assert geometry["joint_names"] == [f"panda_joint{i}" for i in range(1, 8)]
    first = geometry["steps"][0]
    assert {b["name"] for b in first["scene"]["bodies"]} >= {"red", "green", "blue", "table"}
    assert all(len(b["pose"]) == 7 and b["shape"]["type"] for b in first["scene"]["bodies"])
    assert all(len(w) == 7 for s in first["segments"] for w in s["waypoints"])
    held_scenes = [s["scene"]["held"] for s in geometry["steps"] if s["scene"]["held"]]
    assert held_scenes and len(held_scenes[0]["hand_to_object"]) == 7
    from PIL import Image

    image = Image.open(png)
    assert image.size[0] >= 480 and image.size[1] >= 360
    assert len({tuple(px) for px in np.asarray(image).reshape(-1, 3)[::97]}) > 20  # not a blank picture


def test_a_plan_verified_before_is_its_cached_chain_not_a_new_sample():
    """With the run's prefix cache, verifying a plan whose every step was verified before
    returns that chain: no new sample of its last step, which can fail where the first held."""
    problem = load(TABLEENV, "task1-all-on-rack", 0)
    ctx, cache = GeometryContext(problem.initial_scene), {}
    steps = [Step("pick", ("red",)), Step("place", ("red", "rack"))]
    first = verify(ctx, problem.initial_scene, steps, cache)
    assert first.ok, first.message()
    samples = ctx.stats.samples
    again = verify(ctx, problem.initial_scene, steps, cache)
    assert again.ok and ctx.stats.samples == samples
    assert [s.params for s in again.steps] == [s.params for s in first.steps]
