"""Observe(): the symbolic state of the simulated world, by the predicate classifiers.

The seed's Observe() turns a camera observation into object-level predicates; here the
observation is the scene as the physics holds it (poses read from the simulation, the
held object from the grasp), and the predicates are the same classifiers that compute a
geometric problem's initial state, so the executor and the planner read one state.
"""

from __future__ import annotations

from dataclasses import replace
from typing import TYPE_CHECKING

import numpy as np

from tamp.geometry.surfaces import bounds, centre_xy, horizontal_faces, over
from tamp.geometry.scene import Box, Grasp, Scene
from tamp.geometry.transforms import Pose
from tamp.model import Atom, Problem
from tamp.registry import Registry
from tamp.verify.outcome import scene_state as classify  # the atoms true in a scene, by the classifiers

if TYPE_CHECKING:  # physics imports pybullet
    from tamp.execute.physics import PhysicsWorld

State = frozenset[tuple[str, ...]]  # ground atoms as (predicate, *args), as tamp.validate evaluates them

# Bullet resolves resting contact with a fraction of a millimetre of penetration, which the
# verifier's collision checker counts as a collision (a box "in" the table cannot be lifted
# off it). A body resting within SNAP of a supporting face is read as resting on it, LIFT above.
SNAP = 0.003  # m
LIFT = 1e-4  # m


def upright(scene: Scene) -> Scene:
    """``scene`` with every cube-like box's frame turned, by one of its symmetries, so its z
    axis is the one nearest world up: a box that tumbled onto its side occupies the same
    space as one standing with z up, and the skills' grasps and placements are top-down in
    the box frame. A held box's grasp turns with it (else a placement sampled with the box
    upright would turn the hand sideways). A box whose turned extents would differ keeps its
    frame: the collision world's shapes are the scene's."""
    for name in scene.movable():
        body = scene.body(name)
        if not isinstance(body.shape, Box):
            continue
        rotation = body.pose.matrix()[:3, :3]
        k = int(np.argmax(np.abs(rotation[2])))
        if k == 2 and rotation[2, 2] > 0:
            continue
        j = (k + 1) % 3
        z, x = np.sign(rotation[2, k]) * np.eye(3)[k], np.eye(3)[j]
        turn = np.eye(4)
        turn[:3, :3] = np.column_stack([x, np.cross(z, x), z])  # the new frame's axes in the old one
        size = np.asarray(body.shape.size)
        if not np.allclose(np.abs(turn[:3, :3].T) @ size, size):
            continue
        scene = scene.with_pose(name, Pose.from_matrix(body.pose.matrix() @ turn))
        if scene.held is not None and scene.held.body == name:
            grasp = Grasp(name, Pose.from_matrix(scene.held.hand_to_object.matrix() @ turn))
            scene = scene.grasping(grasp)
    return scene


def settle(scene: Scene) -> Scene:
    """``scene`` with every resting body (not held) moved up onto the face it sinks into.
    Bottom-up, and decided on the scene as read: a block rises by its own sinking plus what
    its support rose, so a tower's blocks follow the one below (deciding on the lifted scene
    would add every lower block's lift to the sinking of those above)."""
    held = scene.held.body if scene.held is not None else None
    resting = sorted((n for n in scene.movable() if n != held), key=lambda n: bounds(scene.body(n))[0][2])
    lifts: dict[str, float] = {}
    for name in resting:
        body = scene.body(name)
        lo, _ = bounds(body)
        centre = centre_xy(body)
        lift = None
        for other, item in scene.bodies.items():
            if other in (name, held):
                continue
            heights, triangles = horizontal_faces(item, up=True)
            near = (np.abs(lo[2] - heights) <= SNAP) & over(triangles, centre)
            if np.any(near):
                rise = lifts.get(other, 0.0) + max(0.0, float(heights[near].max()) + LIFT - float(lo[2]))
                lift = rise if lift is None else max(lift, rise)
        if lift:
            lifts[name] = lift
    for name, lift in lifts.items():
        x, y, z = scene.body(name).pose.position
        scene = scene.with_pose(name, Pose((x, y, z + lift), scene.body(name).pose.quat))
    return scene


REST_SPEED = 0.01  # m/s: a body slower than this is at rest
REST_WAIT = 2.0  # simulated s at most to wait for the scene to come to rest
REST_CHUNK = 0.05  # simulated s between checks


def wait_for_rest(world: "PhysicsWorld") -> float:
    """Step the simulation until every body that is not held is at rest (a dropped box has
    landed): what a camera would wait for before reporting a scene. The simulated s waited."""
    start = world.time
    chunk = max(1, round(REST_CHUNK / world.dt))
    while world.time - start < REST_WAIT:
        if all(world.velocity_of(n) < REST_SPEED for n in world.bodies if n != world.held):
            break
        world.step(chunk)
    return world.time - start


#: Observe()'s ``predicates`` readings besides "geometric": name -> fn(problem, world, scene, geometric
#: state) -> (state, [(atom, geometric, learned) where they differ]). "learned": tamp.learned.predicates.perceive.
PERCEPTIONS: Registry = Registry("predicate reading")
PERCEPTIONS.register_lazy("learned", "tamp.learned.predicates.perceive")


def readings() -> list[str]:
    """Observe()'s ``predicates`` values: ``geometric`` and every registered perception."""
    return ["geometric", *PERCEPTIONS.names()]


def observe(problem: Problem, world: "PhysicsWorld", predicates: str = "geometric",
            disagreements: list | None = None) -> tuple[Scene, State]:  # fmt: skip
    """The simulated scene, once at rest, read as a perception would report it (boxes
    upright in their frames, resting bodies on their supports), and the atoms true in it.
    ``predicates="learned"``: the learned classifiers' atoms instead (:data:`PERCEPTIONS`),
    their disagreements with the geometric ones appended to ``disagreements``."""
    wait_for_rest(world)
    scene = settle(upright(world.observe()))
    state = classify(problem, scene)
    if predicates != "geometric":
        state, differ = PERCEPTIONS.get(predicates)(problem, world, scene, state)
        if disagreements is not None:
            disagreements.extend(differ)
    return scene, state


def atoms_of(state: State) -> list[Atom]:
    """``state`` as a problem's ``init`` (sorted, so a re-planning problem is deterministic)."""
    return [Atom(t[0], tuple(t[1:])) for t in sorted(state)]


def observed_problem(problem: Problem, scene: Scene, state: State) -> Problem:
    """``problem`` starting from what was observed: the planners' input for a replan."""
    return replace(problem, initial_scene=scene, init=atoms_of(state), negative_init=[])
