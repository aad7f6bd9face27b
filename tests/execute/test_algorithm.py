"""Algorithm 1 in PyBullet physics: observe, back up, retry, replan (issue 9 part B).

Real planners, real physics, seeded faults; success is the goal holding in the scene read
back from the simulation. Each fault kind is recovered from on the Panda tower (blocks,
tower3) and on TableEnv's rack (task1); the traces say how.
"""

from __future__ import annotations

import json
import subprocess
import sys
from pathlib import Path

import pytest

import tamp
from tamp.cli import main
from tamp.execute.algorithm import execute
from tamp.execute.faults import FAULT_KINDS, FaultKind, register_fault
from tamp.execute.observe import classify
from tamp.execute.result import ExecutionStatus
from tamp.geometry.transforms import Pose
from tamp.validate import Evaluator
from tamp.verify.replay import scene_from_data

ROOT = Path(__file__).resolve().parents[2]
BLOCKS, TABLEENV = ROOT / "domains" / "blocks", ROOT / "domains" / "tableenv"


def load(family, task: str, seed: int = 0) -> tamp.Problem:
    return tamp.load_problem(family / "problems" / f"{task}.pddl", family / "domain.pddl", seed=seed)


def goal_holds_in(result, problem) -> bool:
    """The goal, by the classifiers, in the result's final scene (the plan JSON format)."""
    scene = scene_from_data(result.final_scene, {"urdf": problem.initial_scene.robot.urdf, "urdf_root": None,
                                                 "base": problem.initial_scene.robot.base.to_list()})  # fmt: skip
    return bool(Evaluator(problem).holds(problem.goal, classify(problem, scene), {}))


def events(result, kind: str) -> list:
    return [e for e in result.trace if e.event == kind]


def test_tower_without_faults_is_built_in_physics():
    problem = load(BLOCKS, "tower3")
    result = tamp.execute(problem, "bfs", seed=0)
    assert result.success, result.reason
    assert result.status is ExecutionStatus.SUCCESS and result.reason == ""
    assert result.plans == [["(pick green)", "(stack green blue)", "(pick red)", "(stack red green)"]]
    assert result.skills_executed == result.plan_length == 4
    assert result.replans == result.retrials == result.backups == 0
    assert goal_holds_in(result, problem) and result.completion == 1.0  # the verdict on the final physical scene
    assert [e.event for e in result.trace][:2] == ["observe", "plan"] and result.trace[-1].goal_holds
    assert all(e.effects_hold and e.ok for e in events(result, "skill"))
    times = [t for t, _ in result.trajectory]
    assert times == sorted(times) and times[-1] <= result.sim_time + 1e-5 and len(result.trajectory[0][1]) == 7
    assert result.sim_time > 5 and result.wall_time > 0
    assert callable(tamp.execute)  # still the call after tamp.execute.* was imported


CASES = [  # (family, task, fault kind); the trace checks per kind are in test_each_fault_kind_is_recovered
    (BLOCKS, "tower3", "displace"),
    (BLOCKS, "tower3", "drop"),
    (BLOCKS, "tower3", "slip"),
    (BLOCKS, "tower3", "intruder"),
    (BLOCKS, "tower3", "noise"),
    (TABLEENV, "task1-all-on-rack", "drop"),
    (TABLEENV, "task1-all-on-rack", "intruder"),
]


@pytest.mark.parametrize("family, task, kind", CASES, ids=[f"{t}-{k}" for _, t, k in CASES])
def test_each_fault_kind_is_recovered(family, task, kind):
    problem = load(family, task)
    spec = "noise=0.005" if kind == "noise" else f"{kind}=1,limit=1"
    result = execute(problem, "bfs", seed=0, faults=spec)
    assert result.success, f"{result.status}: {result.reason}"
    assert goal_holds_in(result, problem)
    assert [f.kind for f in result.faults] == [kind] and result.faults[0].recovered
    assert result.faults_recovered == result.faults_injected == 1
    fault = events(result, "fault")
    assert [e.kind for e in fault] == [kind]
    skills = events(result, "skill")
    if kind == "displace":  # the grasp closes on nothing, L_E fails, the same pick is tried again
        first = skills[0]
        assert not first.ok and "(inhand" in " ".join(first.unmet_effects)
        assert events(result, "retry")[0].step == first.step and result.retrials >= 1
    if kind == "drop":  # back up from the place to the pick of the dropped box
        (backup,) = events(result, "backup")
        assert backup.to_index == backup.from_index - 1
        dropped = result.faults[0].body
        assert backup.to_step == f"(pick {dropped})" and backup.unmet == [f"(inhand {dropped})"]
        following = result.trace[result.trace.index(backup) + 1]
        assert following.event == "retry" and following.step == backup.to_step
    if kind == "slip" and family is BLOCKS:  # the box sits lower in the hand: lowered onto blue, it hits it early
        (retreat,) = events(result, "retreat")
        assert retreat.ok and retreat.contact == f"held:{result.faults[0].body} in collision with blue"
        assert events(result, "retry")[0].step == retreat.step == "(stack green blue)"
    if kind == "intruder":  # seen before the place: placed elsewhere, or the plan changes
        assert result.faults[0].body != skills[-1].step
        assert result.replans >= 1 or len(skills) <= result.plan_length


def test_max_retrials_is_a_failure():
    problem = load(BLOCKS, "tower3")
    result = execute(problem, "bfs", seed=0, faults="displace=1,limit=1", max_retrials=0, max_replans=0)
    assert not result.success and result.status is ExecutionStatus.RETRIALS_EXCEEDED
    assert "(pick green) failed 1 times (max retrials 0)" in result.reason
    assert result.skills_executed == 1 and result.retrials == 0
    assert [f.recovered for f in result.faults] == [False]
    assert events(result, "replan") == []
    assert 0.0 <= result.completion < 1.0


def test_the_execution_verdict_reads_the_final_scene_not_the_runs_own_observation():
    """An execution that observed the goal is a success only where the classifiers find it in
    the final scene: the start of tower3, claimed reached, is no success."""
    from tamp.verify.verdict import Verdict, check_execution

    problem = load(BLOCKS, "tower3")
    claimed = check_execution(problem, True, "", problem.initial_scene)
    assert claimed.verdict is Verdict.SCENE_GOAL_MISSED and claimed.completion < 1.0
    stopped = check_execution(problem, False, "no plan", problem.initial_scene)
    assert stopped.verdict is Verdict.NOT_EXECUTED and stopped.reason == "no plan"


def test_an_llm_planner_replans_from_the_observed_state():
    """llmp (the embedded model with the committed adapter) plans, and after the dropped box
    exhausts its retrials, plans again from the scene as observed."""
    problem = load(TABLEENV, "task1-all-on-rack")
    # a generous planning budget: the model load and decoding share it, and CI machines are busy
    result = execute(problem, "llmp", seed=0, faults="drop=1,limit=1", max_retrials=0, plan_time_limit=120)
    assert result.success, f"{result.status}: {result.reason}"
    plans = events(result, "plan")
    assert [p.planner for p in plans] == ["llmp", "llmp"] and all(p.solved for p in plans)
    assert "max retrials 0" in events(result, "replan")[0].reason
    dropped = result.faults[0].body
    assert result.plans[1][:2] == [f"(pick {dropped})", f"(place {dropped} rack)"]
    assert goal_holds_in(result, problem)


def test_the_time_limit_ends_the_run():
    result = execute(load(BLOCKS, "tower3"), "bfs", seed=0, time_limit=0.01)
    assert result.status is ExecutionStatus.TIME_LIMIT and result.reason == "time limit of 0.01 s reached"
    assert result.skills_executed == 0 and result.final_scene["bodies"]


class KnockOff(FaultKind):
    """Test fault: before a stack onto a block that sits on another, that block is put back
    where the scene started it, unseen (the robot stacks onto it on the table)."""

    name = "test-knock-off"
    start_poses: dict[str, Pose] = {}

    def eligible(self, skill):
        if skill.step.skill != "stack":
            return False
        support = skill.scene.body(skill.step.args[1])
        return support.pose.position[2] > 0.04  # on a block, not on the table

    def start(self, fx, world, skill):
        support = skill.step.args[1]
        world.set_body_pose(support, self.start_poses[support])
        return fx.record(self.name, support, "knocked off the tower")


if KnockOff.name not in FAULT_KINDS:
    register_fault(KnockOff)


def test_replanning_changes_the_plan():
    """The tower's middle block is knocked off, unseen, before the last stack: red lands on
    blue, L_E fails; the back-up reaches (pick green), whose preconditions hold, but no
    motion does (its lookahead, stack green blue, would put green into red); the replan from
    the observed state is a different plan, and it reaches the goal."""
    problem = load(BLOCKS, "tower3")
    KnockOff.start_poses = {n: b.pose for n, b in problem.initial_scene.bodies.items()}
    result = execute(problem, "bfs", seed=0, faults=f"{KnockOff.name}=1,limit=1")
    assert result.success, f"{result.status}: {result.reason}"
    assert [f.kind for f in result.faults] == [KnockOff.name] and result.faults[0].body == "green"
    last_stack = [e for e in events(result, "skill") if e.step == "(stack red green)"][0]
    assert last_stack.ok and not last_stack.effects_hold and "(on red green)" in last_stack.unmet_effects
    (backup,) = events(result, "backup")
    assert (backup.from_step, backup.to_index, backup.to_step) == ("(stack red green)", 0, "(pick green)")
    (no_motion,) = events(result, "motion-failed")
    assert no_motion.step == "(pick green)" and "collision with red" in no_motion.reason
    (replan,) = events(result, "replan")
    assert "no motion" in replan.reason
    assert result.replans == 1 and len(result.plans) == 2
    first, second = result.plans
    assert second != first and second[:2] == ["(unstack red blue)", "(place red)"]
    assert goal_holds_in(result, problem)


def test_tamp_execute_cli_json(tmp_path, capsys):
    out, picture = tmp_path / "run.json", tmp_path / "run.png"
    code = main(["execute", str(BLOCKS / "domain.pddl"), str(BLOCKS / "problems" / "tower3.pddl"), "--seed", "0",
                 "--faults", "drop=1,limit=1", "--json", str(out), "--render", str(picture)])  # fmt: skip
    captured = capsys.readouterr()
    assert code == 0, captured.err
    summary = captured.err.strip().splitlines()[-1]
    assert summary.startswith("; execute bfs: success,") and "1/1 faults recovered" in summary
    assert captured.out.splitlines()[0] == "(pick green)"
    data = json.loads(out.read_text())
    assert data["success"] is True and data["status"] == "success"
    assert {b["name"] for b in data["final_scene"]["bodies"]} == {"table", "red", "green", "blue"}
    assert len(data["final_scene"]["q"]) == 7 and data["final_scene"]["held"] is None
    (fault,) = data["faults"]
    assert fault["kind"] == "drop" and fault["recovered"] is True and fault["step"] == 1 and fault["sim_time"] > 0
    assert {"observe", "plan", "skill", "fault", "backup", "retry"} <= {e["event"] for e in data["trace"]}
    assert data["trajectory"] and len(data["trajectory"][0][1]) == len(data["joint_names"]) == 7
    captions = [k["caption"] for k in data["key_frames"]]
    assert captions[0] == "start" and captions[2] == "2: (stack green blue) (failed)" and len(captions) == 7
    assert picture.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"


def test_tamp_execute_cli_goal_not_reached_exits_1(capsys):
    code = main(["execute", str(BLOCKS / "domain.pddl"), str(BLOCKS / "problems" / "tower3.pddl"), "--seed", "0",
                 "--faults", "displace=1,limit=1", "--max-retrials", "0", "--max-replans", "0"])  # fmt: skip
    err = capsys.readouterr().err.strip().splitlines()
    assert code == 1
    assert err[0] == "tamp: goal not reached: retrials-exceeded: (pick green) failed 1 times (max retrials 0)"


@pytest.mark.parametrize(
    "args, named",
    [
        (["--faults", "drop=0.2,bogus=1"], "bad fault spec item 'bogus=1'"),
        (["--faults", "slip=2"], "bad fault spec item 'slip=2'"),
        (["--max-replans", "-1"], "--max-replans must be >= 0"),
        (["--planner", "nosuch"], "unknown planner 'nosuch'"),
        (["--render", "out.bmp"], "use a .gif or .png"),
    ],
)
def test_tamp_execute_cli_bad_input_is_one_line_exit_2(args, named):
    proc = subprocess.run(
        [sys.executable, "-m", "tamp.cli", "execute", str(BLOCKS / "domain.pddl"),
         str(BLOCKS / "problems" / "tower3.pddl"), *args],
        capture_output=True, text=True, cwd=ROOT, timeout=60,
    )  # fmt: skip
    assert proc.returncode == 2
    lines = proc.stderr.strip().splitlines()
    assert len(lines) == 1 and named in lines[0] and "Traceback" not in proc.stderr


def test_a_problem_without_scene_is_bad_input(capsys):
    code = main(["execute", str(BLOCKS / "domain.pddl"), str(BLOCKS / "problems" / "stack3.pddl")])
    assert code == 2 and "no :scene" in capsys.readouterr().err


def test_tamp_execute_prints_only_the_executed_skills_on_stdout(tmp_path):
    """PyBullet's C module prints a build banner at import (on stdout or stderr, by version);
    tamp.sim.bullet silences it on both."""
    proc = subprocess.run(
        [sys.executable, "-m", "tamp.cli", "execute", str(BLOCKS / "domain.pddl"),
         str(BLOCKS / "problems" / "tower3.pddl"), "--seed", "0"],
        capture_output=True, text=True, cwd=tmp_path, timeout=120,
    )  # fmt: skip
    assert proc.returncode == 0, proc.stderr
    lines = proc.stdout.splitlines()
    assert lines and all(line.startswith("(") and line.endswith(")") for line in lines), proc.stdout
    assert "pybullet build time" not in proc.stdout and "pybullet build time" not in proc.stderr


def test_an_execution_gif_is_its_film_at_ten_frames_a_second_naming_the_fault(tmp_path, capsys):
    from PIL import Image

    from tamp.execute.film import EVERY, film_shots

    problem = tamp.load_problem(BLOCKS / "problems" / "tower3.pddl", tamp.load_domain(BLOCKS / "domain.pddl"))
    result = execute(problem, seed=0, faults="drop=1,limit=1", film=True)
    assert result.success and len(result.film) >= int(result.sim_time / EVERY) - 1
    times = [s.sim_time for s in result.film]
    assert times == sorted(times) and all(b - a <= EVERY + 0.05 for a, b in zip(times, times[1:]))
    (fault,) = result.faults
    captions = [shot[3] for shot in film_shots(result)]
    named = [c for c in captions if "fault: drop" in c]
    assert named and named[0].startswith("2: (stack green blue)"), named  # named where it happened
    assert captions[-1].startswith("end") and captions[-1].endswith("goal reached")
    gif = tmp_path / "run.gif"
    assert main(["execute", str(BLOCKS / "domain.pddl"), str(BLOCKS / "problems" / "tower3.pddl"), "--seed", "0",
                 "--faults", "drop=1,limit=1", "--render", str(gif)]) == 0, capsys.readouterr().err  # fmt: skip
    with Image.open(gif) as image:
        # (a GIF merges identical frames, such as the second held on the end, into one)
        assert image.n_frames >= 0.8 * len(result.film) and image.info["duration"] <= 100  # >= 10 frames a second
