"""The plan JSON: written by ``tamp plan --json`` for every shipped task, valid against the
schema, and replayed in PyBullet by ``tests/plan_replayer.py`` with tamp made unimportable.
"""

from __future__ import annotations

import ast
import copy
import dataclasses
import importlib.util
import json
import math
import shutil
import subprocess
import sys
import xml.etree.ElementTree as ET
from pathlib import Path

import jsonschema
import numpy as np
import pybullet_data
import pytest

import tamp
from tamp.geometry.robot import TCP_LINK, TCP_OFFSET, RobotModel
from tamp.geometry.transforms import Pose
from tamp.plan import Plan
from tamp.plan_json import SCHEMA_VERSION, load_schema, plan_document, to_json

ROOT = Path(__file__).resolve().parents[1]
TABLEENV = ROOT / "domains" / "tableenv"
BLOCKS = ROOT / "domains" / "blocks"
REPLAYER = Path(__file__).resolve().with_name("plan_replayer.py")
# (domain dir, problem file, seed): every shipped task at seed 0, and the tool-use tasks at a second seed.
CASES = [
    *[(TABLEENV, f, 0) for f in sorted((TABLEENV / "problems").glob("*.pddl"))],
    *[(BLOCKS, f, 0) for f in sorted((BLOCKS / "problems").glob("*.pddl"))],
    (TABLEENV, TABLEENV / "problems" / "task2-table-then-under.pddl", 1),
    (TABLEENV, TABLEENV / "problems" / "task4-out-of-reach.pddl", 1),
]
# tamp, its skills and predicates made unimportable: the replayer must run on the file alone.
WITHOUT_TAMP = "import runpy, sys; sys.modules.update(dict.fromkeys(['tamp', 'skills', 'predicates'])); " \
               "sys.argv = sys.argv[1:]; runpy.run_path(sys.argv[0], run_name='__main__')"  # fmt: skip


def cli(*args, cwd: Path = ROOT) -> subprocess.CompletedProcess:
    return subprocess.run([sys.executable, "-m", "tamp.cli", *map(str, args)], capture_output=True, text=True, cwd=cwd)


def replay_without_tamp(*files: Path, cwd: Path = ROOT) -> tuple[int, list[dict], str]:
    run = subprocess.run([sys.executable, "-c", WITHOUT_TAMP, str(REPLAYER), *map(str, files)],
                         capture_output=True, text=True, cwd=cwd)  # fmt: skip
    return run.returncode, json.loads(run.stdout) if run.stdout.strip() else [], run.stderr


def load_replayer():
    spec = importlib.util.spec_from_file_location("plan_replayer", REPLAYER)
    module = importlib.util.module_from_spec(spec)
    sys.modules["plan_replayer"] = module  # dataclasses look their module up while the class is made
    spec.loader.exec_module(module)
    return module


@pytest.fixture(scope="module")
def written(tmp_path_factory) -> dict[tuple[str, int], tuple[subprocess.CompletedProcess, Path]]:
    """``tamp plan --json`` of every case, run once for the module: (problem stem, seed) -> (run, file)."""
    out = tmp_path_factory.mktemp("plans")
    runs = {}
    for family, problem, seed in CASES:
        path = out / f"{problem.stem}-{seed}.json"
        relative = problem.relative_to(ROOT)
        run = cli("plan", (family / "domain.pddl").relative_to(ROOT), relative, "--seed", seed, "--json", path)
        runs[(problem.stem, seed)] = (run, path)
    return runs


@pytest.fixture(scope="module")
def validator() -> jsonschema.Draft202012Validator:
    schema = load_schema()
    jsonschema.Draft202012Validator.check_schema(schema)
    return jsonschema.Draft202012Validator(schema)


def document(written, stem: str, seed: int = 0) -> dict:
    run, path = written[(stem, seed)]
    assert run.returncode == 0, run.stderr
    return json.loads(path.read_text())


# ---------------------------------------------------------------------- written and valid


@pytest.mark.parametrize("family,problem,seed", CASES, ids=[f"{p.stem}-{s}" for _, p, s in CASES])
def test_every_shipped_task_writes_plan_json_valid_against_the_schema(written, validator, family, problem, seed):
    run, path = written[(problem.stem, seed)]
    assert run.returncode == 0 and "Traceback" not in run.stderr, run.stderr
    data = json.loads(path.read_text())
    errors = [f"{e.json_path}: {e.message}" for e in validator.iter_errors(data)]
    assert errors == []
    domain = tamp.load_domain(family / "domain.pddl")
    loaded = tamp.load_problem(problem, domain, seed=seed)
    assert data["schema_version"] == SCHEMA_VERSION and data["seed"] == seed
    assert data["domain"]["name"] == domain.name and data["domain"]["file"] == str((family / "domain.pddl").relative_to(ROOT))
    assert data["problem"]["name"] == loaded.name and data["problem"]["file"] == str(problem.relative_to(ROOT))
    assert data["goal"] == str(loaded.goal) and data["goal"].startswith("(")
    assert data["plan"] == run.stdout.splitlines() and data["solved"]
    assert (data["geometry"] is not None) == (loaded.initial_scene is not None)


def test_tool_use_steps_record_box_goal_and_push_contact(written):
    for stem, skill in [("task2-table-then-under", "push"), ("task4-out-of-reach", "pull")]:
        geometry = document(written, stem)["geometry"]
        step = next(s for s in geometry["steps"] if s["skill"] == skill)
        assert len(step["params"]["box_goal"]) == 2  # the ndarray that used to crash the writer
        (slide,) = [s for s in step["segments"] if s["kind"] == skill]
        contact = slide["contact"]
        assert contact["body"] == step["args"][0] == slide["pushed"] and contact["tool"] == "hook" == slide["held"]
        assert len(contact["poses"]) == len(slide["waypoints"])
        moved = np.array([pose[:2] for pose in contact["poses"]])
        goal = np.asarray(step["params"]["box_goal"])
        assert np.linalg.norm(moved[0] - goal) > 0.02 and np.linalg.norm(moved[-1] - goal) < 1e-3


def test_every_held_segment_carries_its_grasp(written):
    geometry = document(written, "task1-all-on-rack")["geometry"]
    steps = geometry["steps"]
    for i, step in enumerate(steps):
        for segment in step["segments"]:
            assert (segment["grasp"] is None) == (segment["held"] is None), (step["step"], segment["kind"])
            assert segment["fingers"] == step["scene"]["fingers"] and len(segment["fingers"]) == 2
        if step["skill"] == "pick":  # the retreat lifts the object the step's own scene does not hold yet
            retreat = step["segments"][-1]
            after = (steps[i + 1]["scene"] if i + 1 < len(steps) else geometry["final_scene"])["held"]
            assert step["scene"]["held"] is None and retreat["held"] == step["args"][0]
            assert retreat["grasp"] == after["hand_to_object"]


def pybullet_link_pose(urdf: Path, joints: dict[str, float], link: str) -> np.ndarray:
    """The world transform of ``link`` with ``joints`` set, by PyBullet's own forward kinematics."""
    import pybullet as p

    client = p.connect(p.DIRECT)
    try:
        body = p.loadURDF(str(urdf), useFixedBase=True, physicsClientId=client)
        info = [p.getJointInfo(body, j, physicsClientId=client) for j in range(p.getNumJoints(body, physicsClientId=client))]
        for name, value in joints.items():
            p.resetJointState(body, next(i[0] for i in info if i[1].decode() == name), value, physicsClientId=client)
        index = next(i[0] for i in info if i[12].decode() == link)
        state = p.getLinkState(body, index, computeForwardKinematics=True, physicsClientId=client)
    finally:
        p.disconnect(client)
    return Pose(tuple(state[4]), tuple(state[5])).matrix()


def test_tcp_is_recorded_as_the_transform_the_kinematics_use(written):
    geometry = document(written, "task2-table-then-under")["geometry"]
    tcp = geometry["tcp"]
    assert tcp["parent_link"] == TCP_LINK and tcp["parent_to_tcp"] == [0.0, 0.0, TCP_OFFSET, 0.0, 0.0, 0.0, 1.0]
    urdf = Path(pybullet_data.getDataPath()) / geometry["robot"]["urdf"]
    q = geometry["steps"][-1]["segments"][0]["waypoints"][-1]
    fingers = geometry["final_scene"]["fingers"]
    joints = {**dict(zip(geometry["joint_names"], q)), **dict(zip(geometry["finger_joint_names"], fingers))}
    offset = Pose(tuple(tcp["parent_to_tcp"][:3]), tuple(tcp["parent_to_tcp"][3:])).matrix()
    replayed = pybullet_link_pose(urdf, joints, tcp["parent_link"]) @ offset
    np.testing.assert_allclose(replayed, RobotModel.load(geometry["robot"]["urdf"]).tcp(q), atol=1e-6)
    # The schema's note is true: the URDF's own grasp target is elsewhere (0.105 m), tamp uses 0.1034 m.
    target = ET.parse(urdf).getroot().find("joint[@name='panda_grasptarget_hand']/origin")
    assert float(target.get("xyz").split()[2]) == 0.105 != TCP_OFFSET
    description = load_schema()["$defs"]["geometry"]["properties"]["tcp"]["description"]
    assert f"{TCP_OFFSET} m" in description and "panda_grasptarget at 0.105 m" in description


def test_robot_and_pybullet_data_are_identified(written):
    robot = document(written, "tower3")["geometry"]["robot"]
    assert robot["urdf"] == "franka_panda/panda.urdf" and robot["urdf_root"] == "pybullet_data"
    assert len(robot["urdf_sha256"]) == 64 and robot["pybullet_version"].count(".") >= 1


# ---------------------------------------------------------------------- replayed without tamp


def test_tableenv_plans_replay_in_pybullet_without_tamp(written, tmp_path):
    files = [written[(p.stem, s)][1] for family, p, s in CASES if family == TABLEENV]
    for file in files:
        assert file.is_file(), file
    code, reports, stderr = replay_without_tamp(*files, cwd=tmp_path)
    assert len(reports) == len(files), stderr
    for report in reports:
        assert report["penetrations"] == [] and report["mismatches"] == [], report["file"]
        assert report["waypoints"] > 100
    assert code == 0, stderr


def test_blocks_towers_replay_without_tamp(written, tmp_path):
    files = [written[(p.stem, 0)][1] for family, p, _ in CASES if family == BLOCKS and p.stem.startswith("tower")]
    code, reports, stderr = replay_without_tamp(*files, cwd=tmp_path)
    assert code == 0 and all(r["ok"] and r["waypoints"] > 0 for r in reports), stderr or reports


def test_replayer_imports_nothing_of_tamp():
    tree = ast.parse(REPLAYER.read_text())
    modules = {a.name.split(".")[0] for n in ast.walk(tree) if isinstance(n, ast.Import) for a in n.names}
    modules |= {n.module.split(".")[0] for n in ast.walk(tree) if isinstance(n, ast.ImportFrom) and n.module}
    assert modules <= {"__future__", "argparse", "dataclasses", "json", "math", "pathlib", "sys", "pybullet", "pybullet_data"}
    assert not any(isinstance(n, ast.Call) and getattr(n.func, "id", "") == "__import__" for n in ast.walk(tree))


def test_replayer_finds_a_penetration_and_an_unrecorded_push(written, tmp_path):
    """The replayer can fail: a grasp 6 cm too low puts a box into the rack; a push without contact leaves the box."""
    replayer = load_replayer()
    data = document(written, "task2-table-then-under")
    low = copy.deepcopy(data)
    retreat = low["geometry"]["steps"][0]["segments"][-1]  # (pick yellow) lifting yellow off the rack
    grasp = Pose(tuple(retreat["grasp"][:3]), tuple(retreat["grasp"][3:]))
    retreat["grasp"] = (Pose((0.0, 0.0, 0.06)) @ grasp).to_list()  # the tcp's z axis points down
    unpushed = copy.deepcopy(data)
    for step in unpushed["geometry"]["steps"]:
        for segment in step["segments"]:
            if segment["contact"] is not None:
                segment["contact"]["poses"] = [segment["contact"]["poses"][0]] * len(segment["waypoints"])
    (tmp_path / "low.json").write_text(json.dumps(low))
    (tmp_path / "unpushed.json").write_text(json.dumps(unpushed))
    report = replayer.replay_file(tmp_path / "low.json", ROOT)
    assert any("yellow with rack" in f for f in report.penetrations), report.penetrations
    report = replayer.replay_file(tmp_path / "unpushed.json", ROOT)
    assert any(m.startswith("cyan ends") for m in report.mismatches), report.mismatches  # (and the hand runs into it)


def test_mesh_files_are_relative_and_the_plan_replays_elsewhere(tmp_path, validator):
    """A mesh beside the problem is recorded relative to it, one from pybullet_data relative to that."""
    source = tmp_path / "made"
    (source / "meshes").mkdir(parents=True)
    shutil.copy(Path(pybullet_data.getDataPath()) / "cube.obj", source / "meshes" / "post.obj")
    text = (BLOCKS / "problems" / "tower3.pddl").read_text().replace(
        "(movable red",
        '(fixed post :mesh "meshes/post.obj" :scale 0.04 :pose (-0.3 0.5 0.06))\n'
        f'    (fixed cube :mesh "{Path(pybullet_data.getDataPath()) / "cube.obj"}" :scale 0.04 :pose (-0.3 -0.5 0.06))\n'
        "    (movable red",
    )  # fmt: skip
    (source / "tower3-posts.pddl").write_text(text)
    shutil.copy(BLOCKS / "domain.pddl", source / "domain.pddl")
    run = cli("plan", "domain.pddl", "tower3-posts.pddl", "--json", "plan.json", cwd=source)
    assert run.returncode == 0, run.stderr
    data = json.loads((source / "plan.json").read_text())
    assert list(validator.iter_errors(data)) == []
    shapes = {b["name"]: b["shape"] for b in data["geometry"]["final_scene"]["bodies"]}
    assert shapes["post"] == {"type": "mesh", "path": "meshes/post.obj", "root": "problem", "scale": 0.04}
    assert shapes["cube"] == {"type": "mesh", "path": "cube.obj", "root": "pybullet_data", "scale": 0.04}
    moved = tmp_path / "elsewhere" / "copy"
    shutil.copytree(source, moved)
    shutil.rmtree(source)  # nothing may point back to where the plan was made
    code, reports, stderr = replay_without_tamp(moved / "plan.json", cwd=moved)
    assert code == 0 and reports[0]["ok"], stderr or reports


# ---------------------------------------------------------------------- the conversion


@dataclasses.dataclass
class _Sample:
    values: np.ndarray
    where: Path


def test_to_json_converts_anything_to_strict_json():
    class Opaque:
        def __str__(self) -> str:
            return "opaque"

    value = {
        "array": np.arange(3, dtype=np.float32).reshape(1, 3),
        "scalars": (np.int64(2), np.float64(0.5), np.bool_(True)),
        "pose": Pose((1.0, 2.0, 3.0)),
        "nested": [{1: {"s": {3, 1, 2}}}],
        "dataclass": _Sample(np.array([1, 2]), Path("a/b.obj")),
        "special": [math.nan, math.inf, -math.inf],
        "opaque": Opaque(),
    }
    out = to_json(value)
    assert json.loads(json.dumps(out, allow_nan=False)) == {
        "array": [[0.0, 1.0, 2.0]],
        "scalars": [2, 0.5, True],
        "pose": [1.0, 2.0, 3.0, 0.0, 0.0, 0.0, 1.0],
        "nested": [{"1": {"s": [1, 2, 3]}}],
        "dataclass": {"values": [1, 2], "where": "a/b.obj"},
        "special": ["NaN", "Infinity", "-Infinity"],
        "opaque": "opaque",
    }
    assert type(out["scalars"][0]) is int and type(out["scalars"][2]) is bool


def test_an_unsolved_plan_of_a_problem_read_from_text_is_valid_too(validator):
    domain = tamp.load_domain(BLOCKS / "domain.pddl")
    problem = tamp.load_problem((BLOCKS / "problems" / "stack3.pddl").read_text(), domain)
    plan = Plan([], "bfs", False, "exhausted", "search space exhausted", {"h_init": math.inf, "expanded": np.int64(3)})
    data = json.loads(json.dumps(plan_document(plan, problem, seed=None), allow_nan=False))
    assert list(validator.iter_errors(data)) == []
    assert data["problem"]["file"] is None and data["problem"]["sha256"] is None and data["geometry"] is None
    assert data["stats"] == {"h_init": "Infinity", "expanded": 3} and data["scene_seed"] is None
