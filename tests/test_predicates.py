"""The geometric predicate classifiers in ``predicates/`` on small hand-built scenes.

Every classifier is checked on cases where it must hold and cases where it must not;
the scenes are built from :mod:`tamp.geometry.scene` values directly (no problem files).
"""

from __future__ import annotations

import math

import pytest

import predicates.spatial
from predicates.reach import WORKSPACE
from predicates.spatial import REST_GAP
from tamp.geometry.classifiers import PREDICATES, classify
from tamp import TampError
from tamp.geometry.scene import Body, Box, Compound, Cylinder, Grasp, Robot, Scene, Sphere
from tamp.geometry.transforms import Pose

CUBE = Box((0.05, 0.05, 0.05))
TABLE = Body("table", Box((1.6, 1.2, 0.04)), Pose((0.4, 0.0, -0.02)), movable=False)


def at(x: float, y: float, z: float, yaw: float = 0.0) -> Pose:
    return Pose.from_xyz_rpy((x, y, z), (0.0, 0.0, yaw))


def cube(name: str, x: float, y: float, z: float = 0.025, yaw: float = 0.0) -> Body:
    return Body(name, CUBE, at(x, y, z, yaw))


def scene(*bodies: Body, held: str | None = None, robot: Robot | None = None) -> Scene:
    grasp = Grasp(held, Pose()) if held is not None else None
    return Scene(robot=robot or Robot(), bodies={b.name: b for b in bodies}, held=grasp)


def rack_body(x: float = 0.6, y: float = -0.1) -> Body:
    """A rack: a 0.22 x 0.5 plate whose underside is at 0.09 m, on four legs."""
    legs = [(Box((0.02, 0.02, 0.09)), Pose((sx * 0.1, sy * 0.24, 0.045))) for sx in (-1, 1) for sy in (-1, 1)]
    plate = (Box((0.22, 0.5, 0.02)), Pose((0.0, 0.0, 0.1)))
    return Body("rack", Compound((plate, *legs)), at(x, y, 0.0), movable=False)


def test_builtin_classifiers_are_registered():
    for name in ("on", "ontable", "clear", "under", "inhand", "handempty", "inworkspace"):
        assert name in PREDICATES  # known from the entry points, before their modules are imported
    assert predicates.spatial.on is PREDICATES.get("on")


# ---------------------------------------------------------------------- on


def test_on_block_resting_on_table():
    s = scene(TABLE, cube("a", 0.4, 0.1))
    assert classify(s, "on", ("a", "table"))
    assert not classify(s, "on", ("table", "a"))


def test_on_allows_a_small_gap_but_not_a_large_one():
    assert classify(scene(TABLE, cube("a", 0.4, 0.0, 0.025 + REST_GAP / 2)), "on", ("a", "table"))
    assert not classify(scene(TABLE, cube("a", 0.4, 0.0, 0.025 + 2 * REST_GAP)), "on", ("a", "table"))


def test_on_needs_the_centre_over_the_support():
    # The table spans x in [-0.4, 1.2]; a cube beyond its edge at the right height is not on it.
    assert not classify(scene(TABLE, cube("a", 1.3, 0.0)), "on", ("a", "table"))


def test_on_stacked_blocks_and_not_transitively():
    s = scene(TABLE, cube("a", 0.4, 0.0), cube("b", 0.41, 0.01, 0.075))
    assert classify(s, "on", ("b", "a"))
    assert not classify(s, "on", ("a", "b"))
    assert not classify(s, "on", ("b", "table"))


def test_on_is_false_for_the_same_body_and_for_a_held_body():
    s = scene(TABLE, cube("a", 0.4, 0.0))
    assert not classify(s, "on", ("a", "a"))
    assert not classify(scene(TABLE, cube("a", 0.4, 0.0), held="a"), "on", ("a", "table"))


def test_on_rack_top_plate():
    s = scene(TABLE, rack_body(), cube("a", 0.6, -0.1, 0.11 + 0.025))
    assert classify(s, "on", ("a", "rack"))
    assert not classify(s, "on", ("a", "table"))


def test_on_uses_the_real_footprint_of_a_rotated_support():
    # A 0.2 m square rotated by 45 degrees: its bounding box corner (0.1, 0.1) is not on it.
    plate = Body("plate", Box((0.2, 0.2, 0.02)), at(0.0, 0.0, 0.01, math.pi / 4), movable=False)
    inside = cube("a", 0.0, 0.05, 0.02 + 0.025)
    corner = cube("b", 0.1, 0.1, 0.02 + 0.025)
    s = scene(plate, inside, corner)
    assert classify(s, "on", ("a", "plate"))
    assert not classify(s, "on", ("b", "plate"))


def test_nothing_rests_on_a_sphere_but_a_ball_rests_on_the_table():
    ball = Body("ball", Sphere(0.03), at(0.4, 0.0, 0.03))
    s = scene(TABLE, ball, cube("a", 0.4, 0.0, 0.06 + 0.025))
    assert classify(s, "on", ("ball", "table"))
    assert not classify(s, "on", ("a", "ball"))


def test_on_cylinder_top():
    can = Body("can", Cylinder(0.04, 0.1), at(0.4, 0.0, 0.05))
    s = scene(TABLE, can, cube("a", 0.41, 0.0, 0.1 + 0.025))
    assert classify(s, "on", ("a", "can"))
    assert classify(s, "on", ("can", "table"))


# ---------------------------------------------------------------------- ontable, clear


def test_ontable_means_resting_on_a_fixed_body():
    s = scene(TABLE, cube("a", 0.4, 0.0), cube("b", 0.4, 0.0, 0.075))
    assert classify(s, "ontable", ("a",))
    assert not classify(s, "ontable", ("b",))
    assert not classify(s, "ontable", ("table",))  # the table is fixed, not a block on a table


def test_clear():
    s = scene(TABLE, cube("a", 0.4, 0.0), cube("b", 0.4, 0.0, 0.075), cube("c", 0.2, 0.3))
    assert classify(s, "clear", ("b",))
    assert classify(s, "clear", ("c",))
    assert not classify(s, "clear", ("a",))
    assert not classify(s, "clear", ("table",))


def test_a_held_block_is_not_clear():
    assert not classify(scene(TABLE, cube("a", 0.4, 0.0), held="a"), "clear", ("a",))


# ---------------------------------------------------------------------- under


def test_box_under_the_rack():
    s = scene(TABLE, rack_body(), cube("a", 0.62, -0.05))
    assert classify(s, "under", ("a", "rack"))
    assert not classify(s, "under", ("rack", "a"))


def test_box_beside_or_on_top_of_the_rack_is_not_under_it():
    beside = scene(TABLE, rack_body(), cube("a", 0.3, -0.1))
    on_top = scene(TABLE, rack_body(), cube("a", 0.6, -0.1, 0.11 + 0.025))
    half_out = scene(TABLE, rack_body(), cube("a", 0.6 + 0.11, -0.1))  # centre on the plate's edge
    assert not classify(beside, "under", ("a", "rack"))
    assert not classify(on_top, "under", ("a", "rack"))
    assert not classify(half_out, "under", ("a", "rack"))


def test_a_block_on_the_table_is_not_under_the_table():
    assert not classify(scene(TABLE, cube("a", 0.4, 0.0)), "under", ("a", "table"))


def test_a_held_box_is_under_nothing():
    assert not classify(scene(TABLE, rack_body(), cube("a", 0.62, -0.05), held="a"), "under", ("a", "rack"))


# ---------------------------------------------------------------------- grasp


def test_inhand_and_handempty():
    free = scene(TABLE, cube("a", 0.4, 0.0), cube("b", 0.2, 0.2))
    holding = scene(TABLE, cube("a", 0.4, 0.0), cube("b", 0.2, 0.2), held="a")
    assert classify(free, "handempty", ())
    assert not classify(free, "inhand", ("a",))
    assert not classify(holding, "handempty", ())
    assert classify(holding, "inhand", ("a",))
    assert not classify(holding, "inhand", ("b",))


# ---------------------------------------------------------------------- reach


@pytest.mark.parametrize(
    ("x", "y", "expected"),
    [
        (0.5, 0.0, True),
        (0.1, 0.0, False),  # too close to the base
        (0.9, 0.0, False),  # too far
        (-0.5, 0.0, False),  # behind the base (bearing pi)
        (0.5 * math.cos(1.9), 0.5 * math.sin(1.9), True),
        (0.5 * math.cos(2.2), 0.5 * math.sin(2.2), False),
    ],
)
def test_inworkspace_ring_sector(x: float, y: float, expected: bool):
    assert classify(scene(cube("a", x, y)), "inworkspace", ("a",)) is expected


def test_inworkspace_follows_the_robot_base():
    turned = Robot(base=Pose.from_xyz_rpy((0.2, 0.0, 0.0), (0.0, 0.0, math.pi)))
    assert classify(scene(cube("a", -0.3, 0.0), robot=turned), "inworkspace", ("a",))
    assert not classify(scene(cube("a", 0.7, 0.0), robot=turned), "inworkspace", ("a",))
    assert WORKSPACE.min_radius < WORKSPACE.max_radius


# ---------------------------------------------------------------------- errors


def test_unknown_body_is_a_tamp_error():
    with pytest.raises(TampError, match="no body ghost"):
        classify(scene(TABLE), "on", ("ghost", "table"))


def test_unknown_classifier_is_a_tamp_error():
    with pytest.raises(TampError, match="unknown predicate classifier"):
        classify(scene(TABLE), "levitating", ("table",))
