"""Observe(predicates="learned") with the committed checkpoints."""

from __future__ import annotations

import pytest
import tamp
from tamp.errors import TampError

from tests.learned.predicates.conftest import BLOCKS, TABLEENV


@pytest.mark.parametrize("domain_dir,problem_file", [(TABLEENV, "task2-table-then-under"), (BLOCKS, "tower3")])
def test_learned_observe_agrees_with_the_geometric_state(domain_dir, problem_file):
    """TableEnv task2 as sampled (two boxes on the rack, one and the hook on the table); blocks
    tower3 with red put on green (a stacked ``on``)."""
    from tamp.execute.observe import observe
    from tamp.execute.physics import PhysicsWorld
    from tamp.geometry.transforms import Pose

    domain = tamp.load_domain(str(domain_dir / "domain.pddl"))
    problem = tamp.load_problem(str(domain_dir / "problems" / f"{problem_file}.pddl"), domain, seed=3)
    scene = problem.initial_scene
    if problem_file == "tower3":
        x, y, _ = scene.body("green").pose.position
        scene = scene.with_pose("red", Pose((x, y, 0.0755), scene.body("green").pose.quat))
    with PhysicsWorld(scene, seed=3) as world:
        _, geometric = observe(problem, world)
        found: list = []
        _, learned = observe(problem, world, predicates="learned", disagreements=found)
    assert found == [] and learned == geometric
    assert ("on", "red", "green") in learned if problem_file == "tower3" else ("on", "yellow", "rack") in learned


def test_an_unknown_reading_is_an_error():
    from tamp.execute.observe import observe
    from tamp.execute.physics import PhysicsWorld

    domain = tamp.load_domain(str(BLOCKS / "domain.pddl"))
    problem = tamp.load_problem(str(BLOCKS / "problems" / "tower3.pddl"), domain, seed=3)
    with PhysicsWorld(problem.initial_scene, seed=3) as world:
        with pytest.raises(TampError, match="unknown predicate reading"):
            observe(problem, world, predicates="learnt")


def test_disagreements_are_recorded_as_atom_geometric_learned(tiny_checkpoint):
    from tamp.execute.observe import observe
    from tamp.execute.physics import PhysicsWorld
    from tamp.learned.predicates.perceive import use_checkpoint

    domain = tamp.load_domain(str(BLOCKS / "domain.pddl"))
    problem = tamp.load_problem(str(BLOCKS / "problems" / "tower3.pddl"), domain, seed=3)
    use_checkpoint("blocks", tiny_checkpoint[0])  # a few steps' training: it disagrees somewhere or not at all
    try:
        with PhysicsWorld(problem.initial_scene, seed=3) as world:
            _, geometric = observe(problem, world)
            found: list = []
            _, learned = observe(problem, world, predicates="learned", disagreements=found)
    finally:
        use_checkpoint("blocks", None)
    for atom, was, now in found:
        assert atom[0] in ("on", "inhand") and was == (atom in geometric) and now == (atom in learned) and was != now
    assert learned ^ geometric == {atom for atom, _, _ in found}
    assert ("handempty",) in learned  # not a learned predicate: geometric


def test_execute_with_learned_predicates_reads_the_state_with_them_and_reports_disagreements(tmp_path):
    import json
    import subprocess
    import sys

    domain = tamp.load_domain(str(BLOCKS / "domain.pddl"))
    problem = tamp.load_problem(str(BLOCKS / "problems" / "tower3.pddl"), domain, seed=4)
    result = tamp.execute(problem, "bfs", seed=4, predicates="learned", time_limit=120)
    assert result.success and result.predicates == "learned"
    assert all(len(d) == 3 for d in result.disagreements)  # the committed checkpoint: [atom, geometric, learned]
    out = tmp_path / "run.json"
    root = BLOCKS.parent.parent
    r = subprocess.run([sys.executable, "-m", "tamp.cli", "execute", str(BLOCKS / "domain.pddl"), str(BLOCKS / "problems" / "tower3.pddl"),
                        "--seed", "4", "--predicates", "learned", "--json", str(out)], capture_output=True, text=True, cwd=root,
                       timeout=300)  # fmt: skip
    assert r.returncode == 0, r.stderr
    bad = subprocess.run([sys.executable, "-m", "tamp.cli", "execute", str(BLOCKS / "domain.pddl"),
                          str(BLOCKS / "problems" / "tower3.pddl"), "--predicates", "neural"],
                         capture_output=True, text=True, cwd=root, timeout=120)  # fmt: skip
    assert bad.returncode == 2 and "unknown reading 'neural'; choose from geometric, learned" in bad.stderr
    assert len(bad.stderr.strip().splitlines()) == 1
    data = json.loads(out.read_text())
    assert data["success"] and data["predicates"] == "learned"
    assert data["disagreements"] == [list(d) for d in result.disagreements]
