"""What a closed-loop execution returns: the verdict, counts, the final scene and the trace.

The trace is typed: one event dataclass per thing Algorithm 1 does (observe, plan, back
up, retry, execute a skill, fail to find a motion), in the order it did them.
"""

from __future__ import annotations

from dataclasses import dataclass, field, fields
from enum import StrEnum
from typing import Any, ClassVar

from tamp.execute.faults import FaultRecord
from tamp.jsonable import to_json


class ExecutionStatus(StrEnum):
    """How an execution ended. A ``str``, so JSON and comparisons with text keep working."""

    SUCCESS = "success"  # the goal holds in the simulated scene
    RETRIALS_EXCEEDED = "retrials-exceeded"  # a skill failed past MAX_RETRIALS, in the last plan
    NO_APPLICABLE_SKILL = "no-applicable-skill"  # backing up found no skill of the last plan whose preconditions hold
    NO_MOTION = "no-motion"  # the last plan's next skill had no motion from the observed scene
    PLAN_EXHAUSTED = "plan-exhausted"  # the last plan ran to its end without reaching the goal
    NO_PLAN = "no-plan"  # the planner found no plan from the observed state
    TIME_LIMIT = "time-limit"  # the wall-clock budget ran out
    GOAL_NOT_HELD = "goal-not-held"  # observed as reached, but the classifiers do not find the goal in the final scene


# ---------------------------------------------------------------------- trace events


@dataclass
class Event:
    """One entry of the trace; ``sim_time`` is the simulation clock when it happened."""

    event: ClassVar[str] = ""
    sim_time: float

    def to_dict(self) -> dict[str, Any]:
        return {"event": self.event, **{f.name: to_json(getattr(self, f.name)) for f in fields(self)}}


@dataclass
class Observed(Event):
    """Observe(): the scene read from the simulation and the atoms classified in it."""

    event: ClassVar[str] = "observe"
    atoms: list[str] = field(default_factory=list)
    goal_holds: bool = False


@dataclass
class Planned(Event):
    """Plan(o, L_G): one planner call from the observed state (``attempt`` 0 is the first plan)."""

    event: ClassVar[str] = "plan"
    attempt: int = 0
    planner: str = ""
    solved: bool = False
    steps: list[str] = field(default_factory=list)
    reason: str = ""
    seconds: float = 0.0


@dataclass
class Replanned(Event):
    """The last plan failed (``reason``): plan again from the observed state."""

    event: ClassVar[str] = "replan"
    attempt: int = 0
    reason: str = ""


@dataclass
class BackedUp(Event):
    """The preconditions of ``from_step`` do not hold: back to the latest earlier skill whose do."""

    event: ClassVar[str] = "backup"
    from_index: int = 0
    from_step: str = ""
    to_index: int = 0
    to_step: str = ""
    unmet: list[str] = field(default_factory=list)  # of from_step's preconditions


@dataclass
class Retried(Event):
    """A plan step runs again (``retrial``: the how-manieth time again)."""

    event: ClassVar[str] = "retry"
    index: int = 0
    step: str = ""
    retrial: int = 0


@dataclass
class MotionFailed(Event):
    """No motion for the next skill from the observed scene."""

    event: ClassVar[str] = "motion-failed"
    index: int = 0
    step: str = ""
    reason: str = ""


@dataclass
class Retreated(Event):
    """No motion could start where the robot is (``contact``): the tcp was lifted ``height`` m first."""

    event: ClassVar[str] = "retreat"
    index: int = 0
    step: str = ""
    contact: str = ""
    height: float = 0.0
    ok: bool = False


@dataclass
class Faulted(Event):
    """A fault was injected (its record is in :attr:`ExecutionResult.faults` too)."""

    event: ClassVar[str] = "fault"
    kind: str = ""
    step: str = ""
    body: str | None = None
    detail: str = ""


@dataclass
class SkillExecuted(Event):
    """π ran until f_T ended it; then L_E was checked on the observed state."""

    event: ClassVar[str] = "skill"
    index: int = 0  # in the current plan
    step: str = ""
    ok: bool = False  # what the policy reported
    termination: str = ""
    reason: str = ""
    duration: float = 0.0  # simulated s
    effects_hold: bool = False
    unmet_effects: list[str] = field(default_factory=list)
    motion_seconds: float = 0.0  # wall s spent verifying its motion from the observed scene
    learned: dict[str, float] = field(default_factory=dict)  # a learned π's / f_T's counts (fallbacks, early ends)


# ---------------------------------------------------------------------- the result


@dataclass
class KeyFrame:
    """The scene as observed at the start and after every skill (for ``--render`` and the JSON)."""

    caption: str
    sim_time: float
    scene: Any  # tamp.geometry.scene.Scene
    fingers: list[float]

    def to_dict(self) -> dict[str, Any]:
        from tamp.verify.replay import scene_data  # the plan JSON's scene format

        scene = scene_data(self.scene, self.fingers)
        return {"caption": self.caption, "sim_time": round(self.sim_time, 4), "scene": scene}


@dataclass
class ExecutionResult:
    """The outcome of :func:`tamp.execute`."""

    status: ExecutionStatus
    reason: str = ""
    planner: str = ""
    seed: int = 0
    plan_length: int = 0  # of the first plan
    plans: list[list[str]] = field(default_factory=list)  # every plan made, first to last
    skills_executed: int = 0
    replans: int = 0
    retrials: int = 0
    backups: int = 0
    sim_time: float = 0.0  # simulated s
    wall_time: float = 0.0  # s
    skill_time: float = 0.0  # wall s spent in the skills' policies (physics stepping and the control loop)
    stepping_time: float = 0.0  # wall s of that spent stepping the physics
    final_scene: dict | None = None  # plan JSON geometry.final_scene format
    faults: list[FaultRecord] = field(default_factory=list)
    trajectory: list[tuple[float, list[float]]] = field(default_factory=list)  # (sim time, arm q) per control tick
    joint_names: list[str] = field(default_factory=list)
    trace: list[Event] = field(default_factory=list)
    key_frames: list[KeyFrame] = field(default_factory=list)
    film: list = field(default_factory=list)  # tamp.execute.film.Shot every 0.2 simulated s, when filmed
    predicates: str = "geometric"  # how Observe() read the state
    disagreements: list[tuple[str, bool, bool]] = field(default_factory=list)  # ("(on a b)", geometric, learned) per differing reading
    completion: float = 0.0  # the share of the goal's conjuncts holding in the final scene (tamp.verify.verdict)

    @property
    def success(self) -> bool:
        return self.status is ExecutionStatus.SUCCESS

    def __bool__(self) -> bool:
        return self.success

    @property
    def faults_injected(self) -> int:
        return len(self.faults)

    @property
    def faults_recovered(self) -> int:
        return sum(f.recovered for f in self.faults)

    @property
    def real_time_factor(self) -> float:
        """Simulated seconds per wall second (planning and motion verification included)."""
        return self.sim_time / self.wall_time if self.wall_time > 0 else float("inf")

    @property
    def skill_real_time_factor(self) -> float:
        """Simulated seconds per wall second spent executing skills (no planning, no motion verification)."""
        return self.sim_time / self.skill_time if self.skill_time > 0 else float("inf")

    @property
    def physics_real_time_factor(self) -> float:
        """Simulated seconds per wall second spent stepping the physics."""
        return self.sim_time / self.stepping_time if self.stepping_time > 0 else float("inf")

    def summary(self) -> str:
        """``; execute P: STATUS, N skills, R replans, T retrials, F/G faults recovered, sim S s, wall W s``."""
        return (f"; execute {self.planner}: {self.status}, {self.skills_executed} skills, {self.replans} replans, "
                f"{self.retrials} retrials, {self.backups} back-ups, "
                f"{self.faults_recovered}/{self.faults_injected} faults recovered, sim {self.sim_time:.2f} s, "
                f"wall {self.wall_time:.2f} s ({self.real_time_factor:.1f}x real time)")  # fmt: skip

    def to_dict(self) -> dict[str, Any]:
        return {
            "success": self.success,
            "status": str(self.status),
            "reason": self.reason,
            "planner": self.planner,
            "seed": self.seed,
            "plan_length": self.plan_length,
            "plans": self.plans,
            "skills_executed": self.skills_executed,
            "replans": self.replans,
            "retrials": self.retrials,
            "backups": self.backups,
            "faults_injected": self.faults_injected,
            "faults_recovered": self.faults_recovered,
            "sim_time": round(self.sim_time, 4),
            "wall_time": round(self.wall_time, 4),
            "skill_time": round(self.skill_time, 4),
            "stepping_time": round(self.stepping_time, 4),
            "real_time_factor": to_json(round(self.real_time_factor, 2)),
            "skill_real_time_factor": to_json(round(self.skill_real_time_factor, 2)),
            "physics_real_time_factor": to_json(round(self.physics_real_time_factor, 2)),
            "final_scene": self.final_scene,
            "faults": [f.to_dict() for f in self.faults],
            "joint_names": self.joint_names,
            "trajectory": [[round(t, 5), [round(v, 5) for v in q]] for t, q in self.trajectory],
            "predicates": self.predicates,
            "disagreements": [list(d) for d in self.disagreements],
            "completion": round(self.completion, 4),
            "trace": [e.to_dict() for e in self.trace],
            "key_frames": [k.to_dict() for k in self.key_frames],
        }
