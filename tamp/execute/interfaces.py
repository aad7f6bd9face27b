"""The interfaces of execution: a skill as (L_P, L_E, π, f_T).

L_P and L_E are the domain skill's precondition and effect (``tamp.model``). π and f_T are
objects here, looked up by skill name in :data:`POLICIES` and :data:`TERMINATIONS`, so a
learned policy or termination classifier replaces a hand-written one without the executor
naming either.

A policy executes one skill in a :class:`~tamp.execute.physics.PhysicsWorld` from a
*motion*: the plan JSON's step record (``plan.geometry["steps"][i]``: segments with joint
waypoints, finger values, grasp, held and contact bodies), verified from the scene as
observed when the skill starts. It asks its termination condition after every control
tick and calls the hooks, through which faults act.
"""

from __future__ import annotations

from abc import ABC, abstractmethod
from dataclasses import dataclass, field
from enum import StrEnum
from typing import TYPE_CHECKING, Any

from tamp.registry import Registry

if TYPE_CHECKING:  # physics imports pybullet; the interfaces need only its type
    from tamp.execute.physics import PhysicsWorld
    from tamp.plan import Step


class Termination(StrEnum):
    """What ended a skill (or one of its segments)."""

    RUNNING = "running"  # not ended: keep going
    REACHED = "reached"  # the target configuration, within tolerance
    CONTACT = "contact"  # the expected contact (fingers on the object, hook on the box)
    GRASPED = "grasped"
    RELEASED = "released"
    TIMEOUT = "timeout"  # the segment took longer than its allotted simulated time
    FAILED = "failed"  # e.g. the grasp closed on nothing, the held object fell


@dataclass
class Tick:
    """One control tick as a termination condition sees it."""

    step: "Step"
    segment: dict  # the plan JSON segment being followed
    segment_index: int
    waypoint: int  # index of the waypoint being tracked
    elapsed: float  # simulated seconds since the segment started
    allotted: float  # simulated seconds the segment's time parametrisation gives it


@dataclass
class SkillRun:
    """The outcome of executing one skill in physics."""

    ok: bool
    reason: str = ""  # why not ok, in words (one line)
    termination: Termination = Termination.REACHED
    sim_time: float = 0.0  # simulated seconds the skill took
    trajectory: list[tuple[float, list[float]]] = field(default_factory=list)  # (sim time, arm q) per control tick
    details: dict[str, Any] = field(default_factory=dict)  # e.g. measured grasp slip, contact distances


class Hooks:
    """Called by policies while they act; faults subclass this (every method defaults to nothing)."""

    def segment_started(self, world: "PhysicsWorld", step: "Step", segment: dict, index: int) -> None:
        """Before a segment is followed."""

    def tick(self, world: "PhysicsWorld", step: "Step", segment: dict, elapsed: float) -> None:
        """After every control tick (drop, slip and tracking noise act here)."""

    def arm_target(self, q: list[float]) -> list[float]:
        """The joint target actually commanded for the planned ``q`` (noise perturbs it)."""
        return q


class TerminationCondition(ABC):
    """f_T: whether a segment of a skill has ended, and how."""

    def begin(self, step: "Step", motion: dict) -> None:
        """Called by the policy before the skill's first segment (``motion``: its plan JSON
        step record); a condition that must know, e.g., which segment is the last reads it here."""

    @abstractmethod
    def check(self, world: "PhysicsWorld", tick: Tick) -> Termination:
        """RUNNING to continue; anything else ends the segment (REACHED, CONTACT, GRASPED and
        RELEASED as success, TIMEOUT and FAILED as failure)."""


class Policy(ABC):
    """π: the controller that executes one skill from its verified motion."""

    name: str = ""

    @abstractmethod
    def execute(self, world: "PhysicsWorld", step: "Step", motion: dict, termination: TerminationCondition,
                hooks: Hooks) -> SkillRun:  # fmt: skip
        """Execute ``step`` following ``motion`` (a plan JSON step record) until ``termination`` ends
        each segment; return what happened. Never raises for a physical failure: that is ``ok=False``."""


# skill name -> policy / termination factory (a class or a callable returning one)
POLICIES: Registry[Any] = Registry("execution policy")
TERMINATIONS: Registry[Any] = Registry("termination condition")
register_policy = POLICIES.register
register_termination = TERMINATIONS.register
