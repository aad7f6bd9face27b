"""The hand-written π and f_T of pick, place, stack, unstack, pull and push.

:class:`PlannedMotion` follows a verified motion (a plan JSON step record) segment by
segment: each segment's joint waypoints are time-parametrised within the Panda's velocity
limits (:mod:`tamp.execute.control`) and tracked by the joint motors. Where the held object
changes between segments, the policy makes it change physically first: a *grasp* phase
closes the fingers until both touch the object, then attaches it (pick, unstack: between
the approach and the retreat); a *release* phase detaches the object and opens the fingers
(place, stack). A pull or push moves its box only by the hook's contact.

:class:`SegmentTermination` is the default f_T. It sees plan segments and the two phases,
the latter as segments of kind ``"grasp"`` and ``"release"`` (``held``: the object); the
hooks see them too (``hooks.tick``), but ``hooks.segment_started`` only the plan's segments.

A control tick is :data:`CONTROL_STEPS` physics steps. ``SkillRun.trajectory`` holds
(world simulated time, arm q) per tick; ``SkillRun.details``: ``slip_max`` and
``slip_final`` (m, the held object's drift in the hand since it was attached),
``grasp_error`` (m, the grasp the fingers made from the planned one), for a pull or push
``pushed``, ``contact_ticks`` (ticks with the hook touching the box), ``pushed_displacement``
and ``pushed_error`` (m, from the planned end pose, in the table plane), per phase
``segments`` (kind, termination, simulated seconds), and ``real_time_factor``.
"""

from __future__ import annotations

from typing import TYPE_CHECKING

import numpy as np

from tamp.execute.control import JointTrajectory
from tamp.execute.interfaces import (
    POLICIES,
    TERMINATIONS,
    Hooks,
    Policy,
    SkillRun,
    Termination,
    TerminationCondition,
    Tick,
)
from tamp.geometry.robot import FINGER_OPENING
from tamp.verify.replay import pose_from_list

if TYPE_CHECKING:
    from tamp.execute.physics import PhysicsWorld
    from tamp.plan import Step

SKILL_NAMES = ("pick", "place", "stack", "unstack", "pull", "push")
#: Fraction of each joint's velocity limit a segment kind runs at: free motions fast,
#: motions near or in contact slow (a push should be quasi-static: the box stops with the hook).
SPEED = {"transit": 0.4, "transfer": 0.3, "approach": 0.15, "retreat": 0.15, "pull": 0.08, "push": 0.08}
DEFAULT_SPEED = 0.15
GRASP_TIME = 1.0  # s allotted to closing the fingers (0.04 m at 0.2 m/s takes 0.2 s)
RELEASE_TIME = 0.5  # s allotted to opening them
SUCCESS = {Termination.REACHED, Termination.CONTACT, Termination.GRASPED, Termination.RELEASED}
CONTROL_STEPS = 2  # physics steps per control tick: 120 Hz control at PyBullet's 240 Hz (halves Python's share)
MAX_TRAJECTORY = 2000  # (time, q) samples kept per skill run; longer runs are subsampled


class SegmentTermination(TerminationCondition):
    """REACHED when the reference has ended and the arm is within ``tolerance`` of the
    segment's last waypoint; GRASPED when both fingers touch the object and have stopped;
    RELEASED when the fingers are open and off it (or still); FAILED when the fingers closed
    on nothing or the held object left the hand (or slid ``fall`` m in it); TIMEOUT after
    ``timeout_factor`` times the allotted time plus ``slack`` seconds. ``reason`` explains
    the last end."""

    def __init__(self, tolerance: float = 0.015, timeout_factor: float = 3.0, slack: float = 0.5,
                 fall: float = 0.05) -> None:  # fmt: skip
        self.tolerance = tolerance  # rad, per joint (tracking noise of 0.01 rad keeps the error under it)
        self.timeout_factor = timeout_factor
        self.slack = slack
        self.fall = fall  # m: a held object farther than this from its grasp has fallen out
        self.reason = ""

    def _end(self, termination: Termination, reason: str = "") -> Termination:
        self.reason = reason
        return termination

    def overdue(self, tick: Tick) -> bool:
        """Past ``timeout_factor`` times the allotted time plus ``slack``: a TIMEOUT."""
        return tick.elapsed > self.timeout_factor * tick.allotted + self.slack

    def check(self, world: "PhysicsWorld", tick: Tick) -> Termination:
        kind, obj = tick.segment["kind"], tick.segment.get("held")
        if kind == "grasp":
            if world.grasp_contact(obj) and max(abs(v) for v in world.finger_speeds()) < 5e-3:
                return self._end(Termination.GRASPED)
            if sum(world.fingers()) < 2e-3:
                return self._end(Termination.FAILED, f"the grasp closed on nothing: no finger touched {obj}")
        elif kind == "release":
            # Open, and off the object or at rest (a box put down off-centre may lean on an open finger).
            stopped = max(abs(v) for v in world.finger_speeds()) < 1e-3
            if min(world.fingers()) > 0.9 * FINGER_OPENING and (stopped or not any(world.finger_contacts(obj))):
                return self._end(Termination.RELEASED)
        else:
            if obj is not None and world.held != obj:
                return self._end(Termination.FAILED, f"{obj} fell out of the hand during the {kind}")
            if obj is not None and world.slip() > self.fall:
                slid = f"{obj} slid {world.slip():.3f} m out of the grasp during the {kind}"
                return self._end(Termination.FAILED, slid)
            if tick.elapsed >= tick.allotted:
                error = np.abs(np.subtract(world.q(), tick.segment["waypoints"][-1]))
                if error.max() <= self.tolerance:  # the reference is at rest there: no speed test (noise jitters it)
                    return self._end(Termination.REACHED)
        if self.overdue(tick):
            what = f"the {kind}" + (f" of {obj}" if obj and kind in ("grasp", "release") else "")
            late = f"{what} did not end within {tick.elapsed:.2f} s (allotted {tick.allotted:.2f} s)"
            return self._end(Termination.TIMEOUT, late)
        return Termination.RUNNING


class PlannedMotion(Policy):
    """π: track the verified motion's segments in order, grasping and releasing where the held
    object changes. ``speed`` overrides :data:`SPEED` per segment kind; ``control_steps``: physics
    steps per control tick (targets are set, the hooks and f_T asked, once per tick)."""

    name = "planned-motion"

    def __init__(self, speed: dict[str, float] | None = None, control_steps: int = CONTROL_STEPS) -> None:
        self.speed = {**SPEED, **(speed or {})}
        self.control_steps = control_steps

    def start(self, world: "PhysicsWorld", step: "Step", termination: TerminationCondition, hooks: Hooks) -> "PolicyRun":
        """The bookkeeping of one execution (a subclass tracks segments its own way here)."""
        return PolicyRun(world, step, termination, hooks, self.control_steps)

    def execute(self, world: "PhysicsWorld", step: "Step", motion: dict, termination: TerminationCondition,
                hooks: Hooks) -> SkillRun:  # fmt: skip
        run = self.start(world, step, termination, hooks)
        termination.begin(step, motion)
        before = motion.get("scene", {}).get("held")
        held = before["body"] if before else world.held  # what the plan has in the hand before each segment
        for index, segment in enumerate(motion["segments"]):
            want = segment.get("held")
            if want != held:  # the plan grasps or releases here; a held object lost on the way is f_T's to see
                if held is not None and not run.release(held, index):
                    break
                if want is not None and not run.grasp(want, index, segment.get("grasp")):
                    break
            held = want
            hooks.segment_started(world, step, segment, index)
            if not run.follow(segment, index, self.speed.get(segment["kind"], DEFAULT_SPEED)):
                break
        return run.result()


class PolicyRun:
    """One skill execution's bookkeeping: ticks, the trajectory, slip, what ended it."""

    def __init__(self, world: "PhysicsWorld", step: "Step", termination: TerminationCondition, hooks: Hooks,
                 control_steps: int = CONTROL_STEPS) -> None:  # fmt: skip
        self.world, self.step, self.termination, self.hooks = world, step, termination, hooks
        self.control_steps = control_steps
        self.start = world.time
        self.trajectory: list[tuple[float, list[float]]] = []
        self.details: dict = {"slip_max": 0.0, "segments": []}
        self.last = Termination.REACHED
        self.reason = ""
        self.target = np.asarray(world.q())  # the last planned arm target (held still while grasping)

    # -- one control tick -------------------------------------------------------
    def _tick(self, segment: dict, index: int, started: float, allotted: float, waypoint: int) -> Termination:
        world = self.world
        world.step(self.control_steps)
        elapsed = world.time - started
        self.hooks.tick(world, self.step, segment, elapsed)
        self.trajectory.append((round(world.time, 6), world.q()))
        if world.held is not None and world.held == segment.get("held"):
            self.details["slip_max"] = max(self.details["slip_max"], world.slip())
        return self.termination.check(world, Tick(self.step, segment, index, waypoint, elapsed, allotted))

    def _ended(self, segment: dict, result: Termination, started: float, reason: str = "") -> bool:
        self.last = result
        self.details["segments"].append({"kind": segment["kind"], "termination": str(result),
                                         "time": round(self.world.time - started, 4)})  # fmt: skip
        if result in SUCCESS:
            return True
        self.reason = reason or getattr(self.termination, "reason", "") or f"the {segment['kind']} ended: {result}"
        return False

    # -- phases -----------------------------------------------------------------
    def follow(self, segment: dict, index: int, speed: float) -> bool:
        """Track one plan segment; True when it ended in success."""
        world = self.world
        traj = JointTrajectory.fit(segment["waypoints"], [world.velocity[j] for j in world.joints], speed)
        started, pushed = world.time, segment.get("pushed")
        push_start = world.pose(pushed) if pushed in world.bodies else None
        touches = 0
        while True:
            q, qd, k = traj.at(world.time - started + self.control_steps * world.dt)  # the reference at the tick's end
            self.target = q
            world.command_arm(self.hooks.arm_target(list(q)), qd)
            result = self._tick(segment, index, started, traj.duration, k)
            if push_start is not None and segment.get("held") in world.bodies:
                touches += world.touching(segment["held"], pushed)
            if result != Termination.RUNNING:
                break
        if push_start is not None:
            self._record_push(segment, push_start, touches)
        return self._ended(segment, result, started)

    def grasp(self, obj: str, index: int, planned: list[float] | None) -> bool:
        """Close the fingers on ``obj`` and attach it once both touch it."""
        world = self.world
        phase = {"kind": "grasp", "held": obj, "waypoints": [self.target.tolist()]}
        started = world.time
        world.command_fingers(0.0)
        while True:
            world.command_arm(self.hooks.arm_target(self.target.tolist()))
            result = self._tick(phase, index, started, GRASP_TIME, 0)
            if result != Termination.RUNNING:
                break
        reason = ""
        if result in SUCCESS and not world.attach(obj):  # f_T saw contact; the world insists on it too
            result, reason = Termination.FAILED, f"both fingers must touch {obj} to hold it"
        if result in SUCCESS and planned is not None:
            made = world.hand_to_object(obj).position
            self.details["grasp_error"] = float(np.linalg.norm(np.subtract(made, pose_from_list(planned).position)))
        if result not in SUCCESS:
            world.release()  # fingers closed on nothing (or on something else): open them again
        return self._ended(phase, result, started, reason)

    def release(self, obj: str, index: int) -> bool:
        """Detach ``obj`` and open the fingers."""
        world = self.world
        phase = {"kind": "release", "held": obj, "waypoints": [self.target.tolist()]}
        started = world.time
        self.details["slip_final"] = world.slip()
        world.release()
        while True:
            world.command_arm(self.hooks.arm_target(self.target.tolist()))
            result = self._tick(phase, index, started, RELEASE_TIME, 0)
            if result != Termination.RUNNING:
                break
        return self._ended(phase, result, started)

    def _record_push(self, segment: dict, start, touches: int) -> None:
        world, body = self.world, segment["pushed"]
        end = world.pose(body)
        planned = segment["contact"]["poses"][-1] if segment.get("contact") else None
        self.details["pushed"] = body
        self.details["contact_ticks"] = touches
        self.details["pushed_displacement"] = float(np.linalg.norm(np.subtract(end.position[:2], start.position[:2])))
        if planned is not None:
            self.details["pushed_error"] = float(np.linalg.norm(np.subtract(end.position[:2], planned[:2])))

    def result(self) -> SkillRun:
        world = self.world
        if world.held is not None:
            self.details["slip_final"] = world.slip()
        self.details["real_time_factor"] = world.real_time_factor
        trajectory = self.trajectory
        if len(trajectory) > MAX_TRAJECTORY:
            stride = int(np.ceil(len(trajectory) / MAX_TRAJECTORY))
            trajectory = trajectory[::stride] + ([trajectory[-1]] if (len(trajectory) - 1) % stride else [])
        self.details.update(getattr(self.termination, "details", {}))  # e.g. a learned f_T's counts
        ok = self.last in SUCCESS
        return SkillRun(ok, "" if ok else self.reason, self.last, world.time - self.start, trajectory, self.details)


def policy_for(skill: str) -> Policy:
    """A fresh π for ``skill`` from :data:`POLICIES`."""
    return POLICIES.get(skill)()


def termination_for(skill: str) -> TerminationCondition:
    """A fresh f_T for ``skill`` from :data:`TERMINATIONS`."""
    return TERMINATIONS.get(skill)()


for _name in SKILL_NAMES:
    POLICIES.register(_name)(PlannedMotion)
    TERMINATIONS.register(_name)(SegmentTermination)
