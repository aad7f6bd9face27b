"""Algorithm 1 of the seed (generalizable task planning): closed-loop execution.

::

    Execute(L_G):                               ExecutePlan(o, L_G, P):
      while replans < MAX_REPLANS:                i = 0
        o = Observe(); P = Plan(o, L_G)           while i < |P|:
        if ExecutePlan(o, L_G, P): success          while not L_P(P_i)(o): i -= 1 (fail if i < 0)
      failure                                       retrial[P_i] += 1; fail if > MAX_RETRIALS
                                                    ExecuteSkill(P_i); o = Observe()
                                                    if L_G(o): success
                                                    i += 1

A skill is (L_P, L_E, π, f_T): L_P and L_E are the domain skill's precondition and effect,
evaluated on the atoms the classifiers read from the simulated scene; π and f_T are looked
up by skill name (:mod:`tamp.execute.policies`); π follows the skill's motion, verified
from the observed scene just before it runs (:mod:`tamp.execute.motion`).

Where this differs from the letter of the seed, and why:

- ``max_replans`` counts plans after the first (``max_replans=0``: one plan, no replan);
  ``max_retrials`` counts runs of one plan step after its first;
- the goal is checked before the first plan (an already-true goal needs no plan);
- after a skill, ``i`` advances only when L_E holds in the observation; otherwise the
  back-up starts from the same skill, so a skill whose effects did not come about is
  retried while its preconditions hold (a missed grasp) and backed up from when not (a
  dropped box: back to its pick) instead of running the next skill on a state the plan
  did not produce;
- a skill with no motion from the observed scene ends the plan (a replan searches other
  plans, with geometric backtracking, which retrying the same step cannot);
- after a skill and before the next, a robot in collision where it stands (a box that
  slipped in the hand pressed onto its support, a finger that came down on a displaced
  box) first lifts its tcp straight up (:meth:`_Run.retreat`) and observes again: no
  verified motion can start in collision, and a pressed box is not where it rests;
- a planner call that finds no plan ends the run: nothing has moved since, so the same
  call from the same state would find the same nothing.
"""

from __future__ import annotations

import time
from collections import Counter
from dataclasses import dataclass, field
from typing import TYPE_CHECKING

from tamp.deadline import Deadline
from tamp.execute.faults import Faults, FaultSpec
from tamp.execute.film import Film
from tamp.execute.motion import MotionPlanner
from tamp.execute.observe import State, observe, observed_problem
from tamp.execute.result import (
    BackedUp,
    Event,
    ExecutionResult,
    ExecutionStatus,
    Faulted,
    KeyFrame,
    MotionFailed,
    Observed,
    Planned,
    Replanned,
    Retreated,
    Retried,
    SkillExecuted,
)
from tamp.model import Problem
from tamp.plan import Plan, Step
from tamp.planning import PLANNERS
from tamp.planning import plan as plan_task
from tamp.validate import Evaluator
from tamp.verify.verdict import check_execution

if TYPE_CHECKING:  # physics imports pybullet
    from tamp.execute.physics import PhysicsWorld
    from tamp.geometry.scene import Scene

MAX_REPLANS = 3
MAX_RETRIALS = 2
TIME_LIMIT = 300.0  # wall s for a whole execution: planning, motion verification and simulation
PLAN_TIME_LIMIT = 30.0  # wall s per planner call (a replan that finds nothing should not eat the run)


def _show(atom: tuple[str, ...]) -> str:
    return "(" + " ".join(atom) + ")"


class Logic:
    """L_P, L_E and L_G of a problem's skills, evaluated on observed atom sets."""

    def __init__(self, problem: Problem) -> None:
        self.problem = problem
        self.ev = Evaluator(problem)

    def _skill(self, step: Step):
        skill = self.problem.domain.skills[step.skill]
        return skill, {p.name: a for p, a in zip(skill.parameters, step.args)}

    def unmet_preconditions(self, step: Step, state: State) -> list[str]:
        """The literals of ``step``'s L_P false in ``state`` (empty: it may run)."""
        skill, binding = self._skill(step)
        if self.ev.holds(skill.precondition, state, binding):
            return []
        return self.ev.unmet(skill.precondition, state, binding) or [str(skill.precondition)]

    def unmet_effects(self, step: Step, before: State, after: State) -> list[str]:
        """The literals of ``step``'s L_E (as applied to ``before``) false in ``after``."""
        skill, binding = self._skill(step)
        adds: set = set()
        dels: set = set()
        self.ev.effects(skill.effect, before, binding, adds, dels)
        missing = [_show(a) for a in sorted(adds - after)]
        return missing + [f"(not {_show(a)})" for a in sorted((dels - adds) & after)]

    def goal_holds(self, state: State) -> bool:
        return bool(self.ev.holds(self.problem.goal, state, {}))


@dataclass
class _Run:
    """The mutable state of one execution."""

    problem: Problem
    planner: str
    seed: int
    world: "PhysicsWorld"
    faults: Faults
    motions: MotionPlanner
    deadline: Deadline
    max_retrials: int
    planner_options: dict
    plan_time_limit: float | None = PLAN_TIME_LIMIT
    given: Plan | None = None  # the first plan, made by the caller
    predicates: str = "geometric"  # Observe()'s reading: the geometric classifiers or a learned one
    logic: Logic = field(init=False)
    disagreements: list = field(default_factory=list)  # (atom, geometric, learned) where a learned reading differs
    scene: "Scene | None" = None  # the last observation
    state: State = frozenset()
    trace: list[Event] = field(default_factory=list)
    plans: list[list[str]] = field(default_factory=list)
    trajectory: list = field(default_factory=list)
    skills: int = 0
    retrials: int = 0
    backups: int = 0
    logged_faults: int = 0
    skill_time: float = 0.0
    key_frames: list[KeyFrame] = field(default_factory=list)

    def __post_init__(self) -> None:
        self.logic = Logic(self.problem)

    @property
    def now(self) -> float:
        return round(float(self.world.time), 4)

    def observe(self, caption: str | None = None) -> bool:
        """Observe(): read the scene, classify it, log it (a key frame with ``caption``); whether the goal holds."""
        self.scene, self.state = observe(self.problem, self.world, self.predicates, self.disagreements)
        holds = self.logic.goal_holds(self.state)
        self.trace.append(Observed(self.now, [_show(a) for a in sorted(self.state)], holds))
        if caption is not None:
            self.key_frames.append(KeyFrame(caption, self.now, self.scene, self.world.fingers()))
        return holds

    def retreat(self, index: int, step: Step) -> bool:
        """Before a skill: when no motion can start where the robot is (it, or what it holds, is in collision:
        a box that slipped in the hand pressed onto its support), lift the tcp straight up and
        observe again. Not in the seed: its skills start from wherever the last one stopped,
        a verified motion cannot start in collision. Whether it lifted."""
        from tamp.execute.interfaces import Hooks
        from tamp.execute.policies import policy_for, termination_for

        contact = self.motions.start_collision(self.scene)
        if contact is None:
            return False
        found = self.motions.back_off(self.scene, self.deadline)
        if found is None:
            self.trace.append(Retreated(self.now, index, str(step), contact, 0.0, False))
            return False
        record, height = found
        started = self.now
        run = policy_for(step.skill).execute(self.world, step, record, termination_for(step.skill), Hooks())
        self.trajectory.extend(run.trajectory)
        self.trace.append(Retreated(started, index, str(step), contact, height, run.ok))
        self.observe(f"retreat {height * 100:.0f} cm before {step}")
        return True

    def log_faults(self) -> None:
        """Trace the faults injected since the last call."""
        for record in self.faults.records[self.logged_faults:]:
            self.trace.append(Faulted(record.sim_time, record.kind, record.skill, record.body, record.detail))
        self.logged_faults = len(self.faults.records)

    def make_plan(self, attempt: int) -> list[Step] | None:
        """Plan(o, L_G) from the last observation, with any registered planner."""
        start = time.perf_counter()
        if attempt == 0 and self.given is not None:
            result = self.given
        else:
            result = plan_task(observed_problem(self.problem, self.scene, self.state), self.planner, seed=self.seed,
                          time_limit=self.deadline.child(self.plan_time_limit), **self.planner_options)  # fmt: skip
        steps = [str(s) for s in result.steps] if result.solved else []
        self.trace.append(Planned(self.now, attempt, self.planner, bool(result.solved), steps, result.reason,
                                  round(time.perf_counter() - start, 4)))  # fmt: skip
        if not result.solved:
            return None
        self.plans.append(steps)
        return list(result.steps)

    def execute_plan(self, steps: list[Step]) -> tuple[ExecutionStatus, str]:
        """ExecutePlan(o, L_G, P) from the last observation: SUCCESS, or why this plan failed."""
        from tamp.execute.policies import policy_for, termination_for  # PyBullet only when executing

        runs: Counter[int] = Counter()  # times each plan step has run
        retreats = 0
        i = 0
        while i < len(steps):
            if self.deadline.expired():
                return ExecutionStatus.TIME_LIMIT, f"{self.deadline.describe()} reached"
            j = i
            unmet = self.logic.unmet_preconditions(steps[i], self.state)
            while self.logic.unmet_preconditions(steps[j], self.state):
                j -= 1  # back up: the latest earlier skill whose L_P holds
                if j < 0:
                    return ExecutionStatus.NO_APPLICABLE_SKILL, (
                        f"no skill of the plan up to {steps[i]} applies in the observed state "
                        f"({steps[i]} needs {' '.join(unmet)})")  # fmt: skip
            if j != i:
                self.backups += 1
                self.trace.append(BackedUp(self.now, i, str(steps[i]), j, str(steps[j]), unmet))
            i = j
            step = steps[i]
            if retreats <= self.max_retrials and self.retreat(i, step):
                retreats += 1  # bounded: a retreat that does not get free is not tried forever
                continue  # decide again on what the scene is once the robot is free
            runs[i] += 1
            if runs[i] > 1:
                if runs[i] - 1 > self.max_retrials:
                    why = f"{step} failed {runs[i] - 1} times (max retrials {self.max_retrials})"
                    return ExecutionStatus.RETRIALS_EXCEEDED, why
                self.retrials += 1
                self.trace.append(Retried(self.now, i, str(step), runs[i] - 1))
            motion = self.motions.next_motion(self.scene, steps[i:], self.deadline)
            if not motion.ok:
                self.trace.append(MotionFailed(self.now, i, str(step), motion.reason))
                if self.deadline.expired():
                    return ExecutionStatus.TIME_LIMIT, f"{self.deadline.describe()} reached"
                return ExecutionStatus.NO_MOTION, f"{step}: {motion.reason}"
            started, before = self.now, self.state
            seen = self.faults.begin_skill(self.world, self.skills, step, motion, self.scene)
            self.log_faults()
            if seen:
                runs[i] -= 1  # the world changed in view before the skill started: observe, decide again
                if self.observe(f"before {step}: {self.faults.records[-1].kind}"):
                    return ExecutionStatus.SUCCESS, ""
                continue
            clock = time.perf_counter()
            policy, termination = policy_for(step.skill), termination_for(step.skill)  # π and f_T, by name
            if self.world.film is not None:
                self.world.film.caption = f"{self.skills + 1}: {step}"
            run = policy.execute(self.world, step, motion.record, termination, self.faults)
            self.skill_time += time.perf_counter() - clock
            duration = round(self.now - started, 4)
            self.skills += 1
            self.log_faults()
            self.trajectory.extend(run.trajectory)  # (simulated time, q): the world's clock
            at = len(self.trace)  # the skill's event goes before the observation that judged it
            holds = self.observe(f"{self.skills}: {step}" + ("" if run.ok else f" ({run.termination})"))
            if retreats <= self.max_retrials and self.retreat(i, step):
                retreats += 1  # a skill that ended pressing on something: judge it once free
                holds = self.logic.goal_holds(self.state)
            missed = self.logic.unmet_effects(step, before, self.state)
            learned = {k: v for k, v in run.details.items() if k.startswith(("learned_", "fallback"))}
            self.trace.insert(at, SkillExecuted(started, i, str(step), run.ok, str(run.termination), run.reason,
                                            duration, not missed, missed, round(motion.seconds, 4), learned))  # fmt: skip
            if holds:
                return ExecutionStatus.SUCCESS, ""
            if not missed:
                i += 1
        why = f"the plan ran to its end ({len(steps)} steps) and the goal does not hold"
        return ExecutionStatus.PLAN_EXHAUSTED, why


def _loop(run: "_Run", max_replans: int, deadline: Deadline) -> tuple[ExecutionStatus, str, int]:
    """Algorithm 1's outer loop: observe; done when the goal holds; else plan from the
    observed state and execute, replanning on failure up to ``max_replans`` times. Returns
    (status, reason, plans made)."""
    status, reason, attempt = ExecutionStatus.NO_PLAN, "", 0
    caption = "start"
    while True:
        if run.observe(caption):
            return ExecutionStatus.SUCCESS, "", attempt
        if attempt > max_replans or deadline.expired():
            if deadline.expired():
                last = f"; last: {reason}" if reason else ""
                status, reason = ExecutionStatus.TIME_LIMIT, f"{deadline.describe()} reached{last}"
            return status, reason, attempt
        caption = None
        if attempt > 0:
            run.trace.append(Replanned(run.now, attempt, reason))
        steps = run.make_plan(attempt)
        attempt += 1
        if steps is None:
            last = run.trace[-1]
            status = ExecutionStatus.TIME_LIMIT if deadline.expired() else ExecutionStatus.NO_PLAN
            # nothing has moved since: planning again from the same state would find the same nothing
            return status, f"no plan from the observed state: {last.reason}", attempt
        status, reason = run.execute_plan(steps)
        if status in (ExecutionStatus.SUCCESS, ExecutionStatus.TIME_LIMIT):
            return status, reason, attempt


def execute(
    problem: Problem,
    planner: str = "bfs",
    seed: int | None = None,
    faults: FaultSpec | str | None = None,
    max_replans: int = MAX_REPLANS,
    max_retrials: int = MAX_RETRIALS,
    time_limit: float | None = TIME_LIMIT,
    planner_options: dict | None = None,
    plan_time_limit: float | None = PLAN_TIME_LIMIT,
    plan: Plan | None = None,
    predicates: str = "geometric",
    film: bool = False,
) -> ExecutionResult:
    """Execute ``problem``'s task in PyBullet physics with Algorithm 1: plan from the observed
    state, run each skill's policy, observe, back up, retry, replan.

    ``faults``: a :class:`~tamp.execute.faults.FaultSpec` or its text; ``seed`` (default the
    problem's) seeds planning, physics and faults; ``time_limit``: wall s for everything,
    ``plan_time_limit`` for one planner call; ``planner_options`` go to the planner.
    ``plan``: a plan already made by ``planner`` for the problem's initial scene (as
    ``tamp compare --execute`` has one): it is the first plan instead of a planner call, if
    solved (an unsolved one ends the run as finding no plan would); replans call the planner.
    ``predicates``: how Observe() reads the state, ``"geometric"`` (the classifiers) or
    ``"learned"`` (the point-cloud classifiers of ``DOMAIN/learned/predicates``, which then
    drive the run; their disagreements with the geometric ones are in ``disagreements``).
    ``film``: keep a shot of the world every 0.2 simulated s (``film``, for a GIF).
    """
    from tamp.errors import TampError
    from tamp.execute.physics import PhysicsWorld  # PyBullet only when executing
    from tamp.verify.replay import scene_data

    if problem.initial_scene is None:
        raise TampError(f"problem {problem.name} has no scene to execute in", file=problem.file)
    if planner not in PLANNERS:
        raise PLANNERS.unknown(planner)
    if max_replans < 0 or max_retrials < 0:
        raise TampError("max_replans and max_retrials must be >= 0")
    spec = faults if isinstance(faults, FaultSpec) else FaultSpec.parse(faults)
    seed = problem.planning_seed(seed)
    start = time.perf_counter()
    deadline = Deadline.after(time_limit)
    with PhysicsWorld(problem.initial_scene, seed=seed) as world:
        world.film = Film() if film else None
        motions = MotionPlanner(problem.initial_scene, seed)
        run = _Run(problem, planner, seed, world, Faults(spec, seed), motions, deadline, max_retrials,
                   dict(planner_options or {}), plan_time_limit, given=plan, predicates=predicates)  # fmt: skip
        status, reason, attempt = _loop(run, max_replans, deadline)
        final, fingers, sim_time, rtf = world.observe(), world.fingers(), float(world.time), world.real_time_factor
        stepping = sim_time / rtf if 0 < rtf < float("inf") else 0.0
    judgement = check_execution(problem, status is ExecutionStatus.SUCCESS, reason, final)
    if status is ExecutionStatus.SUCCESS and not judgement.success:
        status, reason = ExecutionStatus.GOAL_NOT_HELD, judgement.reason
    records = run.faults.finish(status is ExecutionStatus.SUCCESS)
    return ExecutionResult(
        status=status,
        reason=reason,
        planner=planner,
        seed=seed,
        plan_length=len(run.plans[0]) if run.plans else 0,
        plans=run.plans,
        skills_executed=run.skills,
        replans=max(0, attempt - 1),
        retrials=run.retrials,
        backups=run.backups,
        sim_time=sim_time,
        wall_time=time.perf_counter() - start,
        skill_time=run.skill_time,
        stepping_time=stepping,
        final_scene=scene_data(final, fingers),
        faults=records,
        trajectory=run.trajectory,
        joint_names=list(motions.ctx.robot.arm_joints),
        trace=run.trace,
        key_frames=run.key_frames,
        film=world.film.shots if film else [],
        predicates=predicates,
        disagreements=[(_show(atom), bool(was), bool(now)) for atom, was, now in run.disagreements],
        completion=judgement.completion,
    )
