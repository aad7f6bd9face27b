"""The ``(:scene ...)`` language: parsing of every shape and field, sampling, scene files,
the initial state computed from a scene, and scene errors outside the malformed corpus
(the corpus, ``tests/data/malformed/problem-scene-*.pddl``, covers one error per file)."""

from __future__ import annotations

import math
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest
import trimesh
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

import tamp
from tamp.geometry.classifiers import register_predicate
from tamp import TampError
from tamp.geometry.initial_state import check_init_matches_scene, initial_atoms
from tamp.geometry.scene import PANDA_HOME, PANDA_URDF, Box, Compound, Cylinder, Grasp, Mesh, Sphere
from tamp.geometry.scene_spec import (
    COLORS,
    DEFAULT_SEED,
    BoxSpec,
    CompoundSpec,
    CylinderSpec,
    MeshSpec,
    SceneSpec,
    SphereSpec,
    Uniform,
    interpenetrating,
)
from tamp.geometry.transforms import Pose
from tamp.lang.parser import parse_scene
from tamp.lang.writer import scene_to_pddl
from tamp.model import Atom

ROOT = Path(__file__).resolve().parents[1]
BLOCKS = ROOT / "domains" / "blocks" / "domain.pddl"
CORPUS = Path(__file__).resolve().parent / "data" / "malformed"


@pytest.fixture(scope="module")
def blocks() -> tamp.Domain:
    return tamp.load_domain(BLOCKS)


@pytest.fixture(scope="module")
def scene_domain() -> tamp.Domain:
    return tamp.load_domain(CORPUS / "_scene_domain.pddl")


def blocks_problem(scene: str, init: str = "", objects: str = "red green blue - block table - object") -> str:
    return f"""(define (problem scene-test)
  (:domain blocks)
  (:objects {objects})
  {init}
  (:scene
{scene})
  (:goal (and (on red green) (on green blue))))
"""


# Three blocks of stack3 (blue on red, green alone) on a table: the hand-written :init below.
STACK3_SCENE = """    (robot panda :base (0 0 0))
    (fixed table :box (1.6 1.2 0.04) :pose (0.4 0 -0.02) :color brown)
    (movable red :box (0.05 0.05 0.05) :pose (0.45 -0.1 0.025) :color red)
    (movable green :box (0.05 0.05 0.05) :pose ((uniform 0.3 0.4) (uniform 0.1 0.2) 0.025)
                   :yaw (uniform -0.5 0.5) :color green)
    (movable blue :box (0.05 0.05 0.05) :pose (0.45 -0.1 0.075) :color blue)"""
STACK3_INIT = "(:init (ontable red) (ontable green) (on blue red) (clear green) (clear blue) (handempty))"


# ---------------------------------------------------------------------- parsing


def test_every_shape_and_field(tmp_path: Path):
    trimesh.creation.box(extents=(0.1, 0.1, 0.1)).export(tmp_path / "cube.obj")
    spec = parse_scene(
        """(:scene
  (robot panda :base (0.1 -0.2 0) :yaw 1.5)
  (fixed table :box (1.6 1.2 4e-2) :pose (0.4 0 -0.02) :color (0.8 0.7 0.6 1))
  (fixed rack :compound ((box (0.22 0.5 0.02) :at (0 0 0.1))
                         (cylinder (0.01 0.09) :at (0.1 0.24 0.045) :yaw 0.5)
                         (sphere 0.01 :at (-0.1 0.24 0.095) :rpy (0.1 0.2 0.3))
                         (mesh "cube.obj" :scale 0.2 :at (0 0 0.12)))
              :pose (0.6 -0.1 0) :color gray)
  (movable hook :compound ((box (0.4 0.02 0.02) :at (0 0 .01)) (box (0.02 0.1 0.02) :at (0.19 0.05 0.01)))
                :pose (0.3 0.25 0) :rpy (0 0 -0.5))
  (movable can :cylinder (0.03 0.1) :pose (+0.3 0.3 0.05) :color (0.1 0.2 0.3))
  (movable ball :sphere 3E-2 :pose (0.2 -0.3 0.03) :color YELLOW)
  (Movable Mug :MESH "cube.obj" :scale 0.5 :pose (0.5 0.3 0.025)))""",
        str(tmp_path / "scene.scene"),
    )
    assert spec.robot.name == "panda" and spec.robot.urdf == PANDA_URDF and spec.robot.q == PANDA_HOME
    assert spec.robot.base == (0.1, -0.2, 0.0) and spec.robot.yaw == 1.5
    assert list(spec.bodies) == ["table", "rack", "hook", "can", "ball", "mug"]
    table, rack, hook, can, ball, mug = spec.bodies.values()
    assert table.shape == BoxSpec((1.6, 1.2, 0.04)) and not table.movable
    assert table.position == (0.4, 0.0, -0.02) and table.color == (0.8, 0.7, 0.6, 1.0)
    assert isinstance(rack.shape, CompoundSpec) and len(rack.shape.parts) == 4
    box, cylinder, sphere, mesh = rack.shape.parts
    assert box.shape == BoxSpec((0.22, 0.5, 0.02)) and box.at == (0.0, 0.0, 0.1)
    assert cylinder.shape == CylinderSpec(0.01, 0.09) and cylinder.rpy == (0.0, 0.0, 0.5)
    assert sphere.shape == SphereSpec(0.01) and sphere.rpy == (0.1, 0.2, 0.3)
    assert mesh.shape == MeshSpec("cube.obj", 0.2)
    assert rack.color == COLORS["gray"]
    assert hook.movable and hook.rpy == (0.0, 0.0, -0.5) and hook.shape.parts[0].at == (0.0, 0.0, 0.01)
    assert can.shape == CylinderSpec(0.03, 0.1) and can.position == (0.3, 0.3, 0.05)
    assert can.color == (0.1, 0.2, 0.3, 1.0)  # RGB gets alpha 1
    assert ball.shape == SphereSpec(0.03) and ball.color == COLORS["yellow"]
    assert mug.shape == MeshSpec("cube.obj", 0.5) and mug.name == "mug"  # names are case-insensitive
    assert not spec.is_random()

    scene = spec.sample(0)
    assert scene.robot.base.position == (0.1, -0.2, 0.0) and math.isclose(scene.robot.base.yaw, 1.5)
    assert isinstance(scene.body("rack").shape, Compound)
    assert [type(s) for s, _ in scene.body("rack").shape.parts] == [Box, Cylinder, Sphere, Mesh]
    assert isinstance(scene.body("ball").shape, Sphere)
    # Mesh paths are resolved relative to the scene's file, so the Scene stands alone.
    assert scene.body("mug").shape == Mesh(str(tmp_path / "cube.obj"), 0.5)
    assert math.isclose(scene.body("hook").pose.yaw, -0.5)


def test_defaults():
    spec = parse_scene("(:scene (movable a :box (1 2 3)))")
    body = spec.bodies["a"]
    assert body.position == (0.0, 0.0, 0.0) and body.rpy == (0.0, 0.0, 0.0)
    assert spec.robot.name == "panda" and spec.robot.base == (0.0, 0.0, 0.0)
    assert spec.bodies["a"].shape == BoxSpec((1.0, 2.0, 3.0))  # integers are numbers too


def test_custom_robot_urdf_and_joint_values():
    spec = parse_scene('(:scene (robot arm :urdf "kuka_iiwa/model.urdf" :q (0 0.5 0 -1 0 1 0) :base (0 0 0.1)))')
    robot = spec.sample(0).robot
    assert robot.urdf == "kuka_iiwa/model.urdf" and robot.q == (0.0, 0.5, 0.0, -1.0, 0.0, 1.0, 0.0)
    with pytest.raises(TampError, match="needs :q"):
        parse_scene('(:scene (robot arm :urdf "kuka_iiwa/model.urdf"))')


def test_numbers_do_not_change_name_lexing(blocks):
    # Names with digits and dashes, typed lists with "-" markers, in a problem with a scene.
    text = blocks_problem(
        """    (fixed table-1 :box (1 1 0.04) :pose (0.4 0 -0.02))
    (movable b-1 :box (0.05 0.05 0.05) :pose (0.4 0 0.025))
    (movable b2 :box (0.05 0.05 0.05) :pose (0.4 0 0.075))""",
        objects="b-1 b2 - block table-1 - object",
    ).replace("(on red green) (on green blue)", "(on b-1 b2)")
    problem = tamp.load_problem(text, blocks)
    assert problem.objects == {"b-1": "block", "b2": "block", "table-1": "object"}
    assert {str(a) for a in problem.init} == {"(on b2 b-1)", "(ontable b-1)", "(clear b2)", "(handempty)"}


# ---------------------------------------------------------------------- sampling


def _positions(spec: SceneSpec, seed: int | None) -> np.ndarray:
    scene = spec.sample(seed)
    return np.array([[*b.pose.position, b.pose.yaw] for b in scene.bodies.values()])


def test_same_seed_same_scene_different_seeds_differ(blocks):
    spec = tamp.load_problem(blocks_problem(STACK3_SCENE), blocks).scene
    assert spec.is_random()
    assert spec.sample(7) == spec.sample(7)
    assert spec.sample(None) == spec.sample(DEFAULT_SEED)
    samples = {tuple(_positions(spec, seed).ravel()) for seed in range(20)}
    assert len(samples) == 20


def test_samples_stay_within_their_ranges(blocks):
    spec = tamp.load_problem(blocks_problem(STACK3_SCENE), blocks).scene
    for seed in range(30):
        green = spec.sample(seed).body("green")
        x, y, z = green.pose.position
        assert 0.3 <= x <= 0.4 and 0.1 <= y <= 0.2 and z == 0.025
        assert -0.5 <= green.pose.yaw <= 0.5
        assert spec.sample(seed).body("red").pose.position == (0.45, -0.1, 0.025)  # fixed numbers stay


def test_uniform_sizes_and_colors():
    spec = parse_scene("(:scene (movable a :box ((uniform 0.02 0.04) 0.05 0.05) :color ((uniform 0 1) 0 0 1)))")
    assert spec.bodies["a"].shape.size[0] == Uniform(0.02, 0.04)
    sizes = {spec.sample(seed).body("a").shape.size[0] for seed in range(10)}
    assert len(sizes) == 10 and all(0.02 <= s <= 0.04 for s in sizes)
    assert 0 <= spec.sample(3).body("a").color[0] <= 1


def test_overlapping_samples_are_redrawn():
    # b's x range overlaps a in about half the draws; every returned sample is overlap-free.
    spec = parse_scene(
        """(:scene (fixed a :box (0.1 0.1 0.1) :pose (0 0 0.05))
                   (movable b :box (0.1 0.1 0.1) :pose ((uniform 0 0.2) 0 0.05)))"""
    )
    assert any(interpenetrating(spec.sample_once(np.random.default_rng(s))) for s in range(15))
    xs = []
    for seed in range(15):
        scene = spec.sample(seed)
        assert interpenetrating(scene) == []
        xs.append(scene.body("b").pose.position[0])
    assert min(xs) >= 0.1 - 1e-4


def test_a_body_resting_on_another_is_not_an_overlap():
    # Touching faces (rotated boxes, meshes) must never count as a pose inside another body.
    spec = parse_scene(
        """(:scene (fixed table :box (1.6 1.2 0.04) :pose (0.4 0 -0.02))
                   (movable a :box (0.05 0.05 0.05) :pose ((uniform 0 0.6) (uniform -0.3 0.3) 0.025) :yaw (uniform -3 3)))"""
    )
    for seed in range(20):
        assert interpenetrating(spec.sample_once(np.random.default_rng(seed))) == []


def test_load_problem_samples_with_the_seed(blocks):
    text = blocks_problem(STACK3_SCENE)
    one, again, other = (tamp.load_problem(text, blocks, seed=s) for s in (1, 1, 2))
    assert one.initial_scene == again.initial_scene != other.initial_scene
    assert isinstance(one.scene, SceneSpec) and one.scene.is_random()


# ---------------------------------------------------------------------- the initial state


def test_init_from_scene_equals_the_hand_written_init(blocks):
    computed = tamp.load_problem(blocks_problem(STACK3_SCENE), blocks, seed=5)
    written = tamp.load_problem(blocks_problem(STACK3_SCENE, STACK3_INIT), blocks, seed=5)
    assert set(computed.init) == set(written.init)
    assert len(computed.init) == len(written.init) == 6
    assert not check_init_matches_scene(written, written.initial_scene)
    # The computed state plans like the symbolic stack3 (shortest plan: 6 steps). Only the
    # symbolic search runs here: tamp.plan would also verify the plan geometrically.
    shortest = next(tamp.enumerate_plans(computed, max_length=8))
    assert len(shortest) == 6


def test_written_init_is_kept_and_differences_are_reported(blocks):
    wrong = "(:init (ontable red) (ontable green) (ontable blue) (clear green) (clear blue) (clear red) (handempty))"
    problem = tamp.load_problem(blocks_problem(STACK3_SCENE, wrong), blocks)
    assert Atom("ontable", ("blue",)) in problem.init  # the written :init wins
    diff = check_init_matches_scene(problem, problem.initial_scene)
    assert diff.missing == [Atom("on", ("blue", "red"))]
    assert set(diff.extra) == {Atom("ontable", ("blue",)), Atom("clear", ("red",))}
    assert "(on blue red): true in the scene, not in :init" in diff.describe()


def test_init_skips_objects_without_bodies_and_unused_predicates(scene_domain):
    # Regions need no body (no classifier decides about them), and (in ?a ?r) is used nowhere.
    problem = tamp.load_problem(
        """(define (problem p) (:domain scene-corpus) (:objects a b - block kitchen - region)
  (:scene (fixed table :box (1 1 0.04) :pose (0.4 0 -0.02))
          (movable a :box (0.05 0.05 0.05) :pose (0.4 0 0.025))
          (movable b :box (0.05 0.05 0.05) :pose (0.3 0.2 0.025)))
  (:goal (on a b)))""",
        scene_domain,
    )
    assert {str(a) for a in problem.init} == {
        "(ontable a)", "(ontable b)", "(clear a)", "(clear b)", "(handempty)",
    }


def _one_place(scene, a: str) -> bool:
    return True


def test_classifier_with_the_wrong_arity_is_an_error():
    # A one-argument classifier under a fresh name, used by a domain with two arguments.
    register_predicate("test-two-place")(_one_place)
    domain = tamp.load_domain(
        """(define (domain d) (:requirements :strips) (:predicates (test-two-place ?x ?y))
  (:action noop :parameters (?x ?y) :precondition (test-two-place ?x ?y) :effect (and)))"""
    )
    with pytest.raises(TampError, match="does not take the predicate's 2 arguments") as info:
        tamp.load_problem(
            "(define (problem p) (:domain d) (:objects a b)\n"
            " (:scene (movable a :box (1 1 1)) (movable b :box (1 1 1) :pose (3 0 0)))\n (:goal (and)))",
            domain,
        )
    assert (info.value.line, info.value.column) == (2, 2)


def test_initial_atoms_directly(blocks):
    problem = tamp.load_problem(blocks_problem(STACK3_SCENE, STACK3_INIT), blocks, seed=2)
    assert set(initial_atoms(problem, problem.initial_scene)) == set(problem.init)
    held = problem.initial_scene.grasping(Grasp("blue", Pose()))
    atoms = {str(a) for a in initial_atoms(problem, held)}
    assert "(inhand blue)" in atoms and "(handempty)" not in atoms and "(on blue red)" not in atoms
    assert "(clear red)" in atoms and "(clear blue)" not in atoms


# ---------------------------------------------------------------------- scene files


def test_scene_file_is_read_relative_to_the_problem(tmp_path: Path, blocks):
    (tmp_path / "scenes").mkdir()
    (tmp_path / "scenes" / "stack3.scene").write_text(f"; the stack3 table\n(:scene\n{STACK3_SCENE})\n")
    problem_file = tmp_path / "stack3.pddl"
    problem_file.write_text(
        blocks_problem("").replace("(:scene\n)", '(:scene-file "scenes/stack3.scene")')
    )
    from_file = tamp.load_problem(problem_file, blocks, seed=4)
    inline = tamp.load_problem(blocks_problem(STACK3_SCENE), blocks, seed=4)
    assert from_file.scene_file == "scenes/stack3.scene"
    assert from_file.scene.file == str(tmp_path / "scenes" / "stack3.scene")
    assert from_file.scene.bodies == inline.scene.bodies
    assert from_file.initial_scene == inline.initial_scene
    assert set(from_file.init) == set(inline.init)
    assert "(:scene" in from_file.to_pddl()  # written inline


def test_errors_in_a_scene_file_point_into_that_file(tmp_path: Path, blocks):
    scene_file = tmp_path / "bad.scene"
    scene_file.write_text("(:scene\n  (movable red :box (0.05 0.05 0.05) :pose (0.4 0 0.025) :color pinkish))\n")
    (tmp_path / "p.pddl").write_text(
        '(define (problem p) (:domain blocks) (:objects red - block)\n  (:scene-file "bad.scene")\n  (:goal (ontable red)))'
    )
    with pytest.raises(TampError) as info:
        tamp.load_problem(tmp_path / "p.pddl", blocks)
    err = info.value
    assert (err.file, err.line, err.column) == (str(scene_file), 2, 65)
    assert "unknown color pinkish" in err.message
    assert err.render().split("\n")[1].strip().startswith("(movable red")


def test_semantic_errors_in_a_scene_file_point_into_that_file(tmp_path: Path, blocks):
    scene_file = tmp_path / "bad.scene"
    scene_file.write_text(
        "(:scene\n  (movable red :box (0.05 0.05 0.05) :pose (0.4 0 0.025))\n"
        "  (movable red2 :box (0.05 0.05 0.05) :pose (0.4 0 0.03)))\n"
    )
    (tmp_path / "p.pddl").write_text(
        '(define (problem p) (:domain blocks) (:objects red red2 - block)\n  (:scene-file "bad.scene")\n  (:goal (ontable red)))'
    )
    with pytest.raises(TampError) as info:
        tamp.load_problem(tmp_path / "p.pddl", blocks)
    err = info.value
    assert (err.file, err.line, err.column) == (str(scene_file), 3, 12)
    assert "body red2 overlaps body red" in err.message
    assert err.render().split("\n")[1] == "      (movable red2 :box (0.05 0.05 0.05) :pose (0.4 0 0.03)))"


def test_syntax_error_in_a_scene_file(tmp_path: Path, blocks):
    (tmp_path / "bad.scene").write_text("(:scene (movable red :box (0.05 0.05 0.05))")
    (tmp_path / "p.pddl").write_text('(define (problem p) (:domain blocks) (:objects red - block) (:scene-file "bad.scene") (:goal (and)))')
    with pytest.raises(TampError, match="unexpected end of file") as info:
        tamp.load_problem(tmp_path / "p.pddl", blocks)
    assert info.value.file == str(tmp_path / "bad.scene")


# ---------------------------------------------------------------------- meshes


def test_mesh_relative_to_the_problem_file(tmp_path: Path, blocks):
    (tmp_path / "meshes").mkdir()
    trimesh.creation.box(extents=(0.05, 0.05, 0.05)).export(tmp_path / "meshes" / "block.obj")
    (tmp_path / "p.pddl").write_text(
        blocks_problem(
            '    (movable red :mesh "meshes/block.obj" :scale 1 :pose (0.4 0 0.025))\n'
            '    (movable green :box (0.05 0.05 0.05) :pose (0.3 0.2 0.025))\n'
            '    (movable blue :box (0.05 0.05 0.05) :pose (0.3 -0.2 0.025))\n'
            '    (fixed table :box (1 1 0.04) :pose (0.4 0 -0.02))'
        )
    )
    problem = tamp.load_problem(tmp_path / "p.pddl", blocks)
    assert problem.initial_scene.body("red").shape == Mesh(str(tmp_path / "meshes" / "block.obj"), 1.0)
    assert tamp.model.Atom("ontable", ("red",)) in problem.init


def test_mesh_without_triangles_is_an_error(tmp_path: Path, blocks):
    (tmp_path / "empty.obj").write_text("# no faces\n")
    (tmp_path / "p.pddl").write_text(
        '(define (problem p) (:domain blocks) (:objects red - block)\n  (:scene (movable red :mesh "empty.obj"))\n  (:goal (and)))'
    )
    with pytest.raises(TampError) as info:
        tamp.load_problem(tmp_path / "p.pddl", blocks)
    assert (info.value.line, info.value.column) == (2, 30)
    assert "empty.obj" in info.value.message


# ---------------------------------------------------------------------- writer, CLI


def test_scene_round_trips_through_the_writer(blocks, tmp_path: Path):
    problem = tamp.load_problem(blocks_problem(STACK3_SCENE), blocks, seed=3)
    text = problem.to_pddl()
    again = tamp.load_problem(text, blocks, seed=3)
    assert again.scene.bodies == problem.scene.bodies and again.scene.robot == problem.scene.robot
    assert again.initial_scene == problem.initial_scene
    assert set(again.init) == set(problem.init)
    assert parse_scene(scene_to_pddl(problem.scene)).bodies == problem.scene.bodies


def test_cli_check_reports_scene_errors():
    path = CORPUS / "problem-scene-overlap.pddl"
    proc = subprocess.run(
        [sys.executable, "-m", "tamp.cli", "check", str(CORPUS / "_scene_domain.pddl"), str(path)],
        capture_output=True, text=True, timeout=60,
    )
    assert proc.returncode == 2, proc.stdout + proc.stderr
    assert "Traceback" not in proc.stderr
    assert f"{path}:9:14: error: body b overlaps body a" in proc.stderr


# ---------------------------------------------------------------------- robustness

SEED = blocks_problem(STACK3_SCENE, objects="red green blue - block table - object")
_TOKENS = ["(", ")", ":box", ":pose", ":yaw", ":color", ":compound", ":mesh", "uniform", "(uniform 0 1)",
           "0.05", "-1", "1e3", "red", "movable", "fixed", "robot", '"x.obj"', "?x", "box"]


@settings(max_examples=150, derandomize=True, database=None, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(st.integers(0, len(SEED)), st.integers(0, 30), st.lists(st.sampled_from(_TOKENS), max_size=4))
def test_mutated_scenes_raise_only_positioned_tamp_errors(start, length, inserted):
    from tamp.lang.parser import parse_problem
    from tamp.lang.checker import check_problem

    text = SEED[:start] + " ".join(inserted) + SEED[start + length :]
    domain = tamp.load_domain(BLOCKS)
    try:
        if "(" in text:
            tamp.load_problem(text, domain)
        else:
            check_problem(parse_problem(text, domain))
    except TampError as err:
        lines = text.split("\n")
        assert err.line is not None and 1 <= err.line <= len(lines), str(err)
        assert 1 <= err.column <= len(lines[err.line - 1]) + 1, str(err)


def test_instantiate_a_problem_built_in_python(blocks):
    from tamp.geometry.initial_state import instantiate_scene

    problem = tamp.Problem("built", blocks, objects={"red": "block", "blue": "block", "table": "object"})
    problem.scene = parse_scene(
        """(:scene (fixed table :box (1 1 0.04) :pose (0.4 0 -0.02))
                   (movable red :box (0.05 0.05 0.05) :pose (0.4 0 0.025))
                   (movable blue :box (0.05 0.05 0.05) :pose (0.4 0 0.075)))"""
    )
    tamp.check_problem(problem)
    scene = instantiate_scene(problem, seed=1)
    assert problem.initial_scene is scene
    assert {str(a) for a in problem.init} == {"(ontable red)", "(on blue red)", "(clear blue)", "(handempty)"}
