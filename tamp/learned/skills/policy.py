"""π learned: :class:`LearnedPolicy` drives the arm with a trained skill model, behind a safety layer.

The policy keeps the verified motion's structure: its segments in order, and the grasp and
release phases where the held object changes (the fingers are not learned). Within a plan
segment, every control tick it reads the observation (:func:`tamp.learned.skills.model.features`:
the step's argument bodies in the tcp frame, fingers, q, the last tick's joint change),
asks the skill's network for the next joint target, and commands it only when it is safe:

- within the joint limits,
- at most ``max_step`` rad from the current joints on every joint (the expert's largest is
  about 0.003 rad per tick), and
- collision-free in the project's FCL checker (:class:`~tamp.geometry.collision.CollisionWorld`)
  against the scene as simulated when the segment started, with the held object.

Otherwise it commands the planned reference for that tick (a fallback). So does a segment
still running :data:`SETTLE_GRACE` after its planned duration: the reference is then at rest
at the segment's end, and the planned motion settles the arm there (``fallback_settle``;
imitation alone drifts near the goal, where few expert ticks differ). The segment's f_T is
the given one (by default REACHED at the segment's last waypoint), the feed-forward velocity
the reference's. ``SkillRun.details`` adds ``learned_ticks``, ``fallbacks`` and the fallbacks
by reason (``fallback_limits``, ``fallback_jump``, ``fallback_collision``, ``fallback_settle``).

Registered as ``"learned"`` in :data:`~tamp.execute.interfaces.POLICIES` (built from the
checkpoint folder in ``$TAMP_LEARNED_SKILLS``); :func:`use_learned` puts it in place of the
default π of each trained skill for the duration of a ``with`` block, so ``tamp.execute``
runs with it, and restores the defaults after.
"""

from __future__ import annotations

import os
from contextlib import contextmanager
from pathlib import Path
from typing import TYPE_CHECKING, Iterator

import numpy as np

from tamp.errors import TampError
from tamp.execute.control import JointTrajectory
from tamp.execute.interfaces import POLICIES, Hooks, Termination, TerminationCondition
from tamp.execute.policies import CONTROL_STEPS, PlannedMotion, PolicyRun
from tamp.learned.skills.model import LearnedSkills, SkillModel, feature_size
from tamp.learned.skills.observation import observation

if TYPE_CHECKING:
    from tamp.execute.physics import PhysicsWorld
    from tamp.geometry.collision import CollisionWorld
    from tamp.plan import Step

MAX_STEP = 0.02  # rad per tick and joint: ~7x the expert's largest commanded change
SETTLE_GRACE = 0.25  # s past a segment's planned duration before the planned motion settles the arm
ENV = "TAMP_LEARNED_SKILLS"


class LearnedPolicy(PlannedMotion):
    """π from a trained skill model (``skills``: a :class:`LearnedSkills`, or its folder; default
    ``$TAMP_LEARNED_SKILLS``), the planned motion as the fallback of its safety layer."""

    name = "learned"

    def __init__(self, skills: LearnedSkills | str | Path | None = None, max_step: float = MAX_STEP,
                 control_steps: int = CONTROL_STEPS) -> None:  # fmt: skip
        super().__init__(control_steps=control_steps)
        if skills is None:
            if not os.environ.get(ENV):
                raise TampError(f"the learned policy needs a checkpoint folder: set {ENV} or pass one")
            skills = os.environ[ENV]
        self.skills = skills if isinstance(skills, LearnedSkills) else LearnedSkills.load(skills)
        self.max_step = max_step

    def start(self, world: "PhysicsWorld", step: "Step", termination: TerminationCondition, hooks: Hooks) -> "PolicyRun":
        model = self.skills.skill(step.skill)
        k = self.skills.max_arguments
        if model.input_size != feature_size(k):
            raise TampError(f"{self.skills.root}: skill {step.skill} takes {model.input_size} inputs, "
                            f"{k} argument slots give {feature_size(k)}")  # fmt: skip
        return _LearnedRun(world, step, termination, hooks, self.control_steps, model=model, k=k,
                           max_step=self.max_step)  # fmt: skip


class _LearnedRun(PolicyRun):
    """:class:`~tamp.execute.policies.PolicyRun` whose segments follow the network, checked tick by tick."""

    def __init__(self, *args, model: SkillModel, k: int, max_step: float, **kw) -> None:
        super().__init__(*args, **kw)
        self.model, self.k, self.max_step = model, k, max_step
        self.args = [a for a in self.step.args if a in self.world.bodies][:k]
        self.checker: "CollisionWorld | None" = None
        self.last_q = np.asarray(self.world.q())
        self.details.update(learned_ticks=0, fallbacks=0, fallback_limits=0, fallback_jump=0, fallback_collision=0,
                            fallback_settle=0)  # fmt: skip

    def _checker(self) -> "CollisionWorld":
        """The FCL checker set to the scene as simulated now (held object included)."""
        from tamp.execute.observe import settle, upright
        from tamp.geometry.collision import CollisionWorld
        from tamp.geometry.robot import RobotModel

        scene = settle(upright(self.world.observe()))  # resting bodies on their faces, as Observe() reads them
        if self.checker is None:
            self.checker = CollisionWorld(RobotModel.load(scene.robot.urdf, scene.robot.base), scene)
        else:
            self.checker.set_scene(scene)
        return self.checker

    def observation(self) -> np.ndarray:
        x, self.last_q = observation(self.world, self.args, self.k, self.last_q)
        return x

    def unsafe(self, proposal: np.ndarray, q: np.ndarray, checker: "CollisionWorld") -> str | None:
        """Why ``proposal`` may not be commanded from ``q`` (None: it may)."""
        robot = checker.robot
        if not robot.within_limits(proposal):
            return "limits"
        if np.abs(proposal - q).max() > self.max_step:
            return "jump"
        if checker.check(proposal) is not None:
            return "collision"
        return None

    def follow(self, segment: dict, index: int, speed: float) -> bool:
        world = self.world
        traj = JointTrajectory.fit(segment["waypoints"], [world.velocity[j] for j in world.joints], speed)
        started = world.time
        checker = self._checker()
        while True:
            reference, qd, k = traj.at(world.time - started + self.control_steps * world.dt)
            x = self.observation()
            q = self.last_q
            proposal = self.model.target(x[None], q[None])[0].astype(float)
            # past its time (the reference at rest at the segment's end) the planned motion settles the arm
            overdue = world.time - started > traj.duration + SETTLE_GRACE
            why = "settle" if overdue else self.unsafe(proposal, q, checker)
            if why is None:
                command = proposal
                self.details["learned_ticks"] += 1
            else:
                command = reference
                self.details["fallbacks"] += 1
                self.details[f"fallback_{why}"] += 1
            self.target = np.asarray(command)
            world.command_arm(self.hooks.arm_target(list(command)), qd)
            result = self._tick(segment, index, started, traj.duration, k)
            if result != Termination.RUNNING:
                break
        return self._ended(segment, result, started)


POLICIES.register(LearnedPolicy.name)(LearnedPolicy)


@contextmanager
def use_learned(skills: LearnedSkills | str | Path, names: list[str] | None = None, max_step: float = MAX_STEP,
                policy: bool = True, termination: bool = False) -> Iterator[LearnedSkills]:  # fmt: skip
    """Within the block, ``tamp.execute`` runs the trained skills (``names``: a subset) with
    :class:`LearnedPolicy` (``policy``) and/or their learned f_T (``termination``,
    :class:`~tamp.learned.skills.termination.LearnedTermination`); the defaults are back afterwards."""
    from tamp.execute.interfaces import TERMINATIONS
    from tamp.learned.skills.termination import LearnedTermination

    learned = skills if isinstance(skills, LearnedSkills) else LearnedSkills.load(skills)
    names = list(learned.models) if names is None else names
    for name in names:
        learned.skill(name)  # a TampError for a skill the checkpoint lacks, before anything changes
    policies = {name: (lambda: LearnedPolicy(learned, max_step)) for name in names} if policy else {}
    terminations = ({name: (lambda m=learned.skill(name): LearnedTermination(m, learned.max_arguments)) for name in names}
                    if termination else {})  # fmt: skip
    with POLICIES.overridden(policies), TERMINATIONS.overridden(terminations):
        yield learned
