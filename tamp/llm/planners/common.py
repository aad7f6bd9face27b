"""What the LLM planners share: one run's clock, symbolic model and vocabulary, its language
session (:mod:`tamp.llm.planners.session`) and geometry handle (:mod:`tamp.verify.handle`), and
the final check.

Every plan an LLM planner returns as solved has passed full geometric verification (from
the initial scene, with the run's prefix cache), ``tamp.validate`` against the
problem's formal goal, and the formal goal in its verified final scene by the predicate
classifiers (:meth:`Run.finish`, by :mod:`tamp.verify.verdict`). ``plan.stats.llm`` (:class:`tamp.stats.LLMUsage`) reports calls, tokens,
seconds and every rejected proposal with its reason; ``plan.stats.geometry`` and ``plan.geometry`` are
filled as :mod:`tamp.verify.planner` fills them.
"""

from __future__ import annotations

import math
import time
from functools import cached_property

from tamp.deadline import Deadline
from tamp.errors import TampError
from tamp.model import Problem
from tamp.plan import Plan, PlanStatus, Step
from tamp.llm.planners.decoding import option_values
from tamp.llm.planners.parsing import Rejection, Vocabulary
from tamp.llm.planners.session import LanguageSession
from tamp.llm.planners.state import Node, Symbolic, objects_of

# The share of a run's time the state space may take. Its filter and distances (which sets
# can hold, how far a set is) drive decoding, pruning and step budgets; without it, on the
# third held-out set's four scenes of 0.5-1.3 million states (200,000 was the cap),
# text2motion solved 3 of 27 rows and llmp 10 of 27, against 15 and 17 of 33 on the others.
# 1.3 million states took 3.3 s to enumerate and 4.7 s for the first distances, on 2 busy cores.
SPACE_SHARE = 0.15


def learned_score(run: "Run", fn, node: Node, step: Step) -> float:
    """A learned feasibility ``fn(problem, scene, step)`` clipped to [0, 1]; a model that
    raises or returns a non-number scores 0 and the error is recorded, so it cannot end a run."""
    try:
        value = float(fn(run.problem, node.scene, step))
    except Exception as exc:
        run.llm.used.errors.append(f"learned feasibility: {type(exc).__name__}: {exc}")
        return 0.0
    return min(max(value, 0.0), 1.0) if math.isfinite(value) else 0.0


def _pddl(atom_text: str) -> str:
    """``on(red, rack)`` -> ``(on red rack)``; ``not on(red, rack)`` -> ``(not (on red rack))``."""
    if atom_text.startswith("not "):
        return f"(not {_pddl(atom_text[4:])})"
    name, _, rest = atom_text.partition("(")
    args = [a.strip() for a in rest.rstrip(")").split(",") if a.strip()]
    return "(" + " ".join([name.strip(), *args]) + ")"


def understood(extra: dict | None) -> str:
    """What the planner read the instruction as, for a failure's message: its first decoded
    goal set in the domain's syntax (``decoded the goal as (and (at ball1 roomb)); ``), or nothing."""
    sets = (extra or {}).get("predicted_goals") or []
    if not sets:
        return ""
    more = f" (and {len(sets) - 1} more)" if len(sets) > 1 else ""
    return f"decoded the goal as {first_goal(extra)}{more}; "


def first_goal(extra: dict | None) -> str:
    """The first decoded goal set of a planner's details, as a PDDL conjunction (with the
    atoms kept false), or ``""`` when none was decoded."""
    sets = (extra or {}).get("predicted_goals") or []
    if not sets:
        return ""
    atoms = [_pddl(a) for a in sets[0]] + [f"(not {_pddl(a)})" for a in (extra or {}).get("forbidden", [])]
    return f"(and {' '.join(atoms)})"


class Run:
    """One LLM planning run: the clock, problem, vocabulary and symbolic model, with a
    language session (``session``; ``llm`` is its account) and, for a problem with a scene,
    a geometry handle (``geometry``)."""

    def __init__(self, problem: Problem, planner: str, backend, seed: int | None, time_limit: Deadline | float | None,
                 examples=None, verify_options=None, adapter: str | bool | None = None):  # fmt: skip
        """``adapter``: for the ``local`` backend, the LoRA adapter to load: a path, ``False``
        for none, or ``None`` (the default) for the domain's own (``<domain>/llm/adapter``)
        unless ``TAMP_LLM_ADAPTER=none``. A model with an adapter was trained on prompts
        without few-shot examples, so it gets none unless ``examples`` are given."""
        if not (problem.instruction or "").strip():
            where = problem.file or f"problem {problem.name}"
            raise TampError(f"{where}: no (:instruction \"...\") to plan from; the {planner} planner reads the task "
                            "from the instruction, not the formal goal")  # fmt: skip
        self.deadline = Deadline.of(time_limit)  # the call's one clock: LLM calls and verification share it
        self.start = self.deadline.start
        self.problem = problem
        self.planner = planner
        self.seed = problem.planning_seed(seed)
        self.vocab = Vocabulary(problem)
        self.symbolic = Symbolic(problem)
        self.session = LanguageSession(problem, backend, adapter, examples)
        self.llm = self.session.account
        self.objects = objects_of(problem)
        self.scene = getattr(problem, "initial_scene", None)
        self.geometry = None
        if self.scene is not None:
            from tamp.verify.handle import GeometryHandle

            self.geometry = GeometryHandle(self.scene, self.seed, self.deadline, verify_options)

    # -- clock --------------------------------------------------------------------------
    def elapsed(self) -> float:
        return time.perf_counter() - self.start

    def out_of_time(self) -> bool:
        return self.deadline.expired()

    # -- state ----------------------------------------------------------------------------
    def root(self) -> Node:
        return Node([], self.symbolic.init, self.scene, [])

    @cached_property
    def state_space(self):
        """The symbolic task's reachable states (:mod:`tamp.search.statespace`), computed on
        first use within :data:`SPACE_SHARE` of the time left; None when there are too many
        to enumerate in it."""
        from tamp.search.statespace import reachable_states

        return reachable_states(self.symbolic.task, deadline=self.deadline.child(fraction=SPACE_SHARE))

    def relations_text(self, node: Node) -> list[str]:
        return [self.vocab.atom_surface(a) for a in node.relations(self.problem, self.symbolic)]

    def executed_text(self, node: Node) -> list[str]:
        return [self.vocab.surface(s.skill, s.args) for s in node.steps]

    def prompt_pair(self, mode: str, node: Node, normalize: str, **kwargs) -> tuple[str, str | None]:
        """The ``mode`` prompt (``goals`` or ``plan``) for ``node`` and, for ``normalize="pmi"``,
        its content-free variant (:meth:`LanguageSession.prompt_pair`)."""
        return self.session.prompt_pair(mode, self.objects, self.relations_text(node), self.problem.instruction or "",
                                        normalize, **kwargs)  # fmt: skip

    def option_values(self, mode: str, node: Node, options: list[str], normalize: str, **kwargs) -> list[float]:
        """One value per continuation option of the ``mode`` prompt (see :mod:`tamp.llm.planners.decoding`)."""
        prompt, null = self.prompt_pair(mode, node, normalize, **kwargs)
        return option_values(self.llm, prompt, options, normalize, null)

    # -- geometry -------------------------------------------------------------------------
    def verify(self, steps: list[Step]):
        """Verification of ``steps`` from the initial scene (:meth:`GeometryHandle.verify`); None without a scene."""
        return None if self.geometry is None else self.geometry.verify(steps)

    def extend(self, node: Node, step: Step, backtrack: bool = False) -> Node | Rejection:
        """``node`` followed by ``step``: the symbolic successor, then geometric feasibility
        (:meth:`GeometryHandle.extend`: ``backtrack=False`` verifies the step alone from the
        node's scene, SayCan's greedy execution; ``True`` the whole prefix from the initial scene)."""
        nxt = self.symbolic.apply(node.symbolic, step)
        if isinstance(nxt, Rejection):
            return nxt
        steps = [*node.steps, step]
        if self.geometry is None:
            return Node(steps, nxt, None, [], node.score)
        chain, why = self.geometry.extend(node.steps, node.scene, node.chain, step, backtrack)
        if chain is None:
            return Rejection(self.vocab.surface(step.skill, step.args), "infeasible", f"geometrically infeasible: {why}")
        return Node(steps, nxt, chain[-1].scene_after, chain, node.score)

    # -- the result -------------------------------------------------------------------------
    def finish(self, steps: list[Step], why_not: str = "", extra: dict | None = None, verified: Plan | None = None) -> Plan:
        """The plan, solved only by the one verdict (:func:`tamp.verify.verdict.check`): it
        validates, its geometry verifies and the goal holds in its verified final scene.

        ``verified``: the same steps as already planned by :func:`tamp.verify.planner.plan_with_geometry`
        (which verified them in full from the initial scene); its replay data is kept instead
        of verifying a second time."""
        from tamp.validate import validate
        from tamp.verify.verdict import Verdict, check

        steps = [s for s in steps if s.skill != "done"]
        plan = Plan(list(steps), self.planner, False, PlanStatus.FAILED, why_not)
        verification = None
        reuse = (verified is not None and verified.solved and list(verified.steps) == steps
                 and (self.geometry is None or verified.geometry is not None))  # fmt: skip
        if reuse:
            plan.geometry = verified.geometry
        elif self.geometry is not None and steps and validate(self.problem, plan).valid:
            verification = self.geometry.verify(steps)
            if verification.ok:
                plan.geometry = self.geometry.replay(verification)
        judgement = check(self.problem, plan)
        if judgement.success:
            plan.solved, plan.status, plan.reason = True, PlanStatus.SOLVED, ""
        else:
            if judgement.verdict is Verdict.UNVERIFIED:
                plan.status, why = PlanStatus.GEOMETRY_FAILED, f"geometric verification failed at {verification.message()}"
            else:
                plan.status = PlanStatus.GOAL_NOT_REACHED
                why = f"the plan does not reach the goal: {judgement.reason}" if judgement.symbolic else judgement.reason
            plan.reason = understood(extra) + (why_not + "; " if why_not else "") + why
        plan.stats.llm = self.llm.usage(self.elapsed(), extra)
        if self.geometry is not None:
            plan.stats.geometry = verified.stats.geometry if reuse else self.geometry.stats(
                self.elapsed() - self.llm.used.seconds, plan.solved, verification)
        return plan
