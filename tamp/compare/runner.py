"""Run planners on problems and seeds in worker processes, and score each run.

A run loads the problem with its seed (a new geometric instance per seed); a suite run
(:mod:`tamp.compare.suite`) then substitutes its row's instruction and formal goal. It
calls ``tamp.plan(problem, planner, seed=seed, time_limit=...)`` and scores the result
itself, never trusting the planner's own ``solved`` alone (:func:`tamp.verify.verdict.judge`,
the verdict every planner reaches its ``solved`` by):

- ``success``: the planner says solved, ``tamp.validate`` accepts the steps against the
  formal goal, and, for a problem with a scene, the plan carries verified geometry for
  exactly these steps and the goal holds in the predicate classifiers' state of its final
  scene (rebuilt from ``plan.geometry["final_scene"]``); ``verdict`` says which check failed;
- ``subgoals``: the fraction of the goal's top-level conjuncts that hold there (a ``forall``
  counts each instance, a disjunctive goal its best disjunct); for a plan without verified
  geometry, in the state ``tamp.validate`` simulates up to the first inapplicable step;
- ``length``, ``seconds`` (wall time of the call), ``llm_calls`` (``stats.llm.calls``),
  ``llm_tokens`` (``stats.llm.tokens``: prompt + completion tokens),
  ``geo_samples`` / ``geo_motion_plans`` (``stats.geometry``).

A planner that raises (an unknown planner, a crash) gives a failed run with ``error`` set; a\nworker that dies gets its job retried (:func:`run_all`), then an ``error`` row.
"""

from __future__ import annotations

import dataclasses
import os
import time
import traceback
from dataclasses import asdict, dataclass
from itertools import product
from pathlib import Path
from typing import TYPE_CHECKING, Callable

from tamp.planning import planner_spec
from tamp.verify.verdict import Verdict, goal_scores, judge  # noqa: F401 (re-exported: compare scores by them)

if TYPE_CHECKING:
    from tamp.model import Problem
    from tamp.plan import Plan

FIELDS = (
    "problem", "family", "scene", "planner", "seed", "success", "verdict", "solved", "subgoals", "length",
    "seconds", "llm_calls", "llm_tokens", "geo_samples", "geo_motion_plans", "status", "error",
    "executed", "exec_success", "exec_replans", "exec_seconds", "exec_reason", "instruction", "decoded_goal", "reason",
)  # fmt: skip


# Rejection kinds that structured decoding rules out (tamp.llm.planners.parsing); preconditions may still fail.
FORM_REJECTIONS = ("malformed", "unknown-skill", "unknown-predicate", "unknown-object", "wrong-arity", "wrong-type")


@dataclass
class Run:
    """One (problem or suite row, planner, seed) run; ``family`` and ``scene`` for suite rows."""

    problem: str
    planner: str
    seed: int
    family: str = ""
    scene: str = ""
    success: bool = False
    verdict: str = ""
    solved: bool = False
    subgoals: float = 0.0
    length: int = 0
    seconds: float = 0.0
    llm_calls: int = 0
    llm_tokens: int = 0
    llm_load_seconds: float = 0.0  # the model's cold load, inside ``seconds``
    llm_rejected_form: int = 0  # proposals rejected for syntax, arity, unknown names or types
    llm_rejected_precondition: int = 0
    geo_samples: int = 0
    geo_motion_plans: int = 0
    status: str = ""
    error: str = ""
    # --execute: the plan run closed-loop in PyBullet physics (tamp.execute, Algorithm 1)
    executed: bool = False
    exec_success: bool = False  # the goal holds in the simulated scene at the end
    exec_replans: int = 0
    exec_seconds: float = 0.0
    exec_reason: str = ""
    # what explains a failure without rerunning it
    instruction: str = ""
    decoded_goal: str = ""  # an LLM planner's first decoded goal set, in PDDL
    reason: str = ""  # why the planner stopped (its message)

    def row(self) -> dict:
        return asdict(self)


# --skills: the hand-designed skills, the learned π (behind its safety layer), or learned π and f_T
# (``<domain folder>/learned/skills``, written by ``tamp train-skills``); each is a row of its own
SKILL_VARIANTS = {"planned": "", "learned": "+learned-pi", "learned-ft": "+learned-pi+fT"}


@dataclass(frozen=True)
class Job:
    """``goal`` / ``instruction`` (a suite row's) replace the problem's; ``label`` names the run."""

    problem_path: str
    domain_path: str
    planner: str
    seed: int
    time_limit: float | None
    label: str | None = None
    family: str = ""
    instruction: str | None = None
    goal: str | None = None
    execute: bool = False  # also execute the plan in physics (``tamp compare --execute``)
    skills: str = "planned"  # which π / f_T execute it: one of SKILL_VARIANTS (``--skills``)
    predicates: str = "geometric"  # how Observe() reads the state while executing (``--predicates``)

    def name(self) -> str:
        return self.label or problem_label(self.problem_path)

    def row_planner(self) -> str:
        """The planner as its row names it: executed with learned skills or predicates, the variant is added."""
        if not self.execute:
            return self.planner
        reading = "" if self.predicates == "geometric" else f"+{self.predicates}-predicates"
        return self.planner + SKILL_VARIANTS.get(self.skills, f"+{self.skills}") + reading


def find_domain(problem_path: str | Path) -> Path | None:
    """``domain.pddl`` beside the problem, or one folder up (``domains/X/problems/p.pddl``)."""
    path = Path(problem_path).resolve()
    for folder in (path.parent, path.parent.parent):
        candidate = folder / "domain.pddl"
        if candidate.is_file():
            return candidate
    return None


def problem_label(path: str | Path) -> str:
    return Path(path).stem


# ---------------------------------------------------------------------- scoring


def score(problem: Problem, plan: Plan) -> tuple[bool, float]:
    """(success, sub-goal completion): :func:`judge`'s verdict as a flag."""
    judgement = judge(problem, plan)
    return judgement.success, judgement.completion


def job_problem(job: Job) -> Problem:
    """The job's problem: loaded with its seed; a suite row's instruction and goal substituted."""
    import tamp

    domain = tamp.load_domain(job.domain_path)
    problem = tamp.load_problem(job.problem_path, domain, seed=job.seed)
    if job.goal is not None:
        problem = dataclasses.replace(problem, goal=tamp.parse_formula(job.goal), instruction=job.instruction)
    return problem


# ---------------------------------------------------------------------- one run


def _run(job: Job, **fields) -> Run:
    scene = problem_label(job.problem_path) if job.label else ""
    return Run(job.name(), job.row_planner(), job.seed, family=job.family, scene=scene, **fields)


def run_job(job: Job) -> dict:
    """One (problem, planner, seed) run in this process; never raises. ``job.planner`` may
    carry options (:func:`planner_spec`); the row names the planner as written."""
    run = _run(job)
    start = time.perf_counter()
    try:
        import tamp  # tamp.plan registers the LLM planners on first use

        problem = job_problem(job)
        name, options = planner_spec(job.planner)  # the seed is the problem's (job_problem loaded it with job.seed)
        if job.time_limit is not None:
            options["time_limit"] = job.time_limit
        start = time.perf_counter()
        plan = tamp.plan(problem, name, **options)
        run.seconds = round(time.perf_counter() - start, 4)
        run.solved, run.status, run.length = bool(plan.solved), plan.status, len(plan.steps)
        run.instruction, run.reason = problem.instruction or "", plan.reason
        run.decoded_goal = decoded_goal(plan)
        llm, geo = plan.stats.llm, plan.stats.geometry
        if llm is not None:
            run.llm_calls, run.llm_load_seconds, run.llm_tokens = llm.calls, llm.load_seconds, llm.tokens
            run.llm_rejected_form = sum(llm.rejected_by_kind.get(k, 0) for k in FORM_REJECTIONS)
            run.llm_rejected_precondition = llm.rejected_by_kind.get("precondition", 0)
        if geo is not None:
            run.geo_samples, run.geo_motion_plans = geo.samples, geo.motion_plans
        judgement = judge(problem, plan)
        run.success, run.verdict = judgement.success, judgement.verdict.value
        run.subgoals = round(judgement.completion, 4)
        if job.execute and problem.initial_scene is not None:
            execute_plan(run, problem, name, options, plan, job.skills, Path(job.domain_path).parent, job.predicates)
    except Exception as exc:  # noqa: BLE001 -- a planner failure is a failed run, never a traceback
        run.seconds = round(time.perf_counter() - start, 4)
        message = getattr(exc, "message", None) or str(exc) or type(exc).__name__
        run.error = f"{type(exc).__name__}: {message}".replace("\n", " ")
        run.status = run.verdict = Verdict.ERROR.value
        if os.environ.get("TAMP_COMPARE_DEBUG"):
            traceback.print_exc()
    return run.row()


def decoded_goal(plan: Plan) -> str:
    """An LLM planner's first decoded goal set as a PDDL conjunction, or ``""``."""
    from tamp.llm.planners.common import first_goal

    llm = plan.stats.llm
    return first_goal(llm.details if llm is not None else None)


def execute_plan(run: Run, problem: Problem, planner: str, options: dict, plan: Plan, skills: str = "planned",
                 domain_dir: Path | None = None, predicates: str = "geometric") -> None:  # fmt: skip
    """Execute ``plan`` closed-loop in physics (replans call ``planner``) into ``run``'s exec
    columns, as SayCan reports execution success beside plan success; ``skills`` (a
    :data:`SKILL_VARIANTS` key) picks the hand-designed or the domain's learned π / f_T,
    ``predicates`` Observe()'s reading (``geometric`` or ``learned``: the point-cloud classifiers).
    An unsolved plan is not executed (it fails as a plan already)."""
    import contextlib

    import tamp

    run.executed = True
    if not plan.solved:
        run.exec_reason = "no plan to execute"
        return
    start = time.perf_counter()
    planner_options = {k: v for k, v in options.items() if k != "time_limit"}  # execute gives each call its budget
    learned = contextlib.nullcontext()
    if skills != "planned":
        from tamp.learned.skills.policy import use_learned

        learned = use_learned(Path(domain_dir or ".") / "learned" / "skills", termination=skills == "learned-ft")
    with learned:
        result = tamp.execute(problem, planner=planner, planner_options=planner_options, plan=plan, predicates=predicates)
    run.exec_seconds = round(time.perf_counter() - start, 4)
    run.exec_success, run.exec_replans, run.exec_reason = result.success, result.replans, result.reason


# ---------------------------------------------------------------------- all runs


def jobs_for(problems: list[str], planners: list[str], seeds: list[int], time_limit: float | None,
             domain: str | None = None) -> list[Job]:  # fmt: skip
    out = []
    for path, planner, seed in product(problems, planners, seeds):
        domain_path = domain or str(find_domain(path))
        out.append(Job(str(path), domain_path, planner, seed, time_limit))
    return out


def _label(job: Job) -> str:
    return f"{job.planner} {job.name()} seed {job.seed}"


def _progress_line(done: Job, row: dict, running: list[Job]) -> str:
    """What a finished run says: "llmp task1 seed 0: solved in 2.8 s; running text2motion task1 seed 0"."""
    seconds = row.get("seconds")
    took = f" in {seconds:.1f} s" if isinstance(seconds, (int, float)) else ""
    now = f"; running {', '.join(map(_label, running))}" if running else ""
    return f"{_label(done)}: {row.get('status') or row.get('verdict') or 'done'}{took}{now}"


def run_all(jobs: list[Job], workers: int = 1, progress: Callable[[str], None] | None = None, *,
            backend: str = "process", address: str | None = None, retries: int = 2,
            on_row: Callable[[dict], None] | None = None) -> list[dict]:  # fmt: skip
    """Every job on ``backend`` (:mod:`tamp.compare.backends`) with ``workers`` workers
    (``process`` with 0: in this process, which sees planners registered here); rows in job
    order. A job whose worker dies is run again, up to ``retries`` more times, then gets an
    ``error`` row saying so: no job is dropped. Each final row goes to ``on_row`` as it
    comes (completion order) and calls ``progress`` (default :func:`tamp.progress.tick`:
    a line on stderr under ``tamp compare``)."""
    from tamp.compare.backends import Crash
    from tamp.compare.backends import backend as make_backend
    from tamp.progress import tick

    progress = progress or tick
    rows: dict[int, dict] = {}
    crashes: dict[int, int] = {}
    # absolute paths: a worker on another node (Ray) or in another folder reads the same files
    jobs = [dataclasses.replace(j, problem_path=os.path.abspath(j.problem_path), domain_path=os.path.abspath(j.domain_path))
            for j in jobs]  # fmt: skip
    with make_backend(backend, run_job, workers, address) as pool:
        for i, job in enumerate(jobs):
            pool.submit(i, job)
        while len(rows) < len(jobs):
            i, outcome = pool.next_done()
            job = jobs[i]
            if isinstance(outcome, Crash):
                crashes[i] = crashes.get(i, 0) + 1
                if crashes[i] <= retries:
                    pool.submit(i, job)
                    continue
                outcome = _run(job, status=Verdict.ERROR.value, verdict=Verdict.ERROR.value,
                               error=f"{outcome.reason}; {crashes[i]} attempts").row()  # fmt: skip
            rows[i] = outcome
            if on_row is not None:
                on_row(outcome)
            progress(_progress_line(job, outcome, [jobs[r] for r in pool.running()]))
    return [rows[i] for i in range(len(jobs))]
