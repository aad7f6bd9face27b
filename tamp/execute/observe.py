"""Observe(): the symbolic state of the simulated world, by the predicate classifiers.

The seed's Observe() turns a camera observation into object-level predicates; here the
observation is the scene as the physics holds it (poses read from the simulation, the
held object from the grasp), and the predicates are the same classifiers that compute a
geometric problem's initial state, so the executor and the planner read one state.
"""

from __future__ import annotations

from dataclasses import replace
from typing import TYPE_CHECKING

from tamp.geometry.initial_state import initial_atoms
from tamp.geometry.scene import Scene
from tamp.model import Atom, Problem

if TYPE_CHECKING:  # physics imports pybullet
    from tamp.execute.physics import PhysicsWorld

State = frozenset[tuple[str, ...]]  # ground atoms as (predicate, *args), as tamp.validate evaluates them


def classify(problem: Problem, scene: Scene) -> State:
    """The atoms true in ``scene``."""
    return frozenset((a.predicate, *a.args) for a in initial_atoms(problem, scene))


def observe(problem: Problem, world: "PhysicsWorld") -> tuple[Scene, State]:
    """The simulated scene and the atoms true in it."""
    scene = world.observe()
    return scene, classify(problem, scene)


def atoms_of(state: State) -> list[Atom]:
    """``state`` as a problem's ``init`` (sorted, so a re-planning problem is deterministic)."""
    return [Atom(t[0], tuple(t[1:])) for t in sorted(state)]


def observed_problem(problem: Problem, scene: Scene, state: State) -> Problem:
    """``problem`` starting from what was observed: the planners' input for a replan."""
    return replace(problem, initial_scene=scene, init=atoms_of(state), negative_init=[])
