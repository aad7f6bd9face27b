"""What the LLM planners share: the backend and its accounting, geometry, and the final check.

Every plan an LLM planner returns as solved has passed full geometric verification (from
the initial scene, with the run's prefix cache), ``tamp.validate`` against the
problem's formal goal, and the formal goal in its verified final scene by the predicate
classifiers (:meth:`Run.goal_in_scene`). ``plan.stats.llm`` (:class:`tamp.stats.LLMUsage`) reports calls, tokens,
seconds and every rejected proposal with its reason; ``plan.stats.geometry`` and ``plan.geometry`` are
filled as :mod:`tamp.verify.planner` fills them.
"""

from __future__ import annotations

import math
import time
from dataclasses import dataclass, field, replace
from functools import cached_property

from tamp.deadline import Deadline
from tamp.errors import TampError
from tamp.llm.base import Generation, LanguageModel, ScoreResult
from tamp.model import Problem
from tamp.plan import Plan, PlanStatus, Step
from tamp.progress import tick
from tamp.stats import LLMUsage
from tamp.llmplan.decoding import option_values
from tamp.llmplan.parsing import Rejection, Vocabulary
from tamp.llmplan.state import Node, Symbolic, objects_of

MAX_REJECTIONS = 200  # kept in stats (the count is exact)
# The share of a run's time the state space may take. Its filter and distances (which sets
# can hold, how far a set is) drive decoding, pruning and step budgets; without it, on the
# third held-out set's four scenes of 0.5-1.3 million states (200,000 was the cap),
# text2motion solved 3 of 27 rows and llmp 10 of 27, against 15 and 17 of 33 on the others.
# 1.3 million states took 3.3 s to enumerate and 4.7 s for the first distances, on 2 busy cores.
SPACE_SHARE = 0.15


def resolve_backend(backend: str | LanguageModel = "local", **options) -> LanguageModel:
    """A :class:`LanguageModel` instance, or one made by name with ``tamp.llm.factory.make_backend``."""
    if isinstance(backend, LanguageModel):
        return backend
    if not isinstance(backend, str):
        raise TampError(f"backend must be a name or a LanguageModel, not {type(backend).__name__}")
    try:
        from tamp.llm.factory import make_backend
    except ImportError:  # before the factory exists: the registry, with the local backend loaded
        import importlib

        from tamp.llm.base import BACKENDS

        if backend not in BACKENDS:
            importlib.import_module(f"tamp.llm.{backend}")
        return BACKENDS.get(backend)(**options)
    return make_backend(backend, **options)


def _adapter_option(problem: Problem, backend, adapter: str | bool | None) -> dict:
    """``{"adapter": path}`` for a ``local`` backend made here, else nothing."""
    import os

    from tamp.llmplan.prompts import adapter_path

    if not isinstance(backend, str) or (backend or os.environ.get("TAMP_LLM_BACKEND") or "local") != "local":
        return {}
    if adapter is False:
        return {"adapter": "none"}
    if adapter is None:
        if os.environ.get("TAMP_LLM_ADAPTER", "").strip().lower() in ("none", "0", "off", "false"):
            return {"adapter": "none"}
        if os.environ.get("TAMP_LLM_ADAPTER"):
            return {}  # the backend reads the path from the environment itself
        found = adapter_path(problem)
        return {"adapter": str(found)} if found is not None else {}
    return {"adapter": str(adapter)}


@dataclass
class LLMAccount:
    """Wraps a backend: counts what this planning run used (``used``) and keeps the rejections."""

    model: LanguageModel
    used: LLMUsage = field(default_factory=LLMUsage)
    adapter_kind: str | None = None
    prompt: str | None = None

    def score(self, prompt: str, options: list[str]) -> ScoreResult | None:
        return self.score_many([(prompt, options)])[0]

    def score_many(self, requests: list[tuple[str, list[str]]]) -> list[ScoreResult | None]:
        """:meth:`score` for several requests at once (one pass on the local backend); each
        request counts as a call."""
        used = self.used
        start = time.perf_counter()
        used.calls += len(requests)
        used.score_calls += len(requests)
        if len(requests) == 1:
            tick(f"LLM call {used.calls} (scoring {len(requests[0][1])} options)")
        else:
            tick(f"LLM calls {used.calls - len(requests) + 1}-{used.calls} (scoring {len(requests)} requests)", len(requests))
        many = getattr(self.model, "score_many", None)
        try:
            if many is None or len(requests) == 1:
                results = [self.model.score(prompt, options) for prompt, options in requests]
            else:
                results = many(requests)
        except Exception as exc:  # a backend failure ends the planner's LLM use, not the process
            used.errors.append(f"score: {type(exc).__name__}: {exc}")
            return [None] * len(requests)
        finally:
            used.seconds += time.perf_counter() - start
        for result in results:
            used.prompt_tokens += int(getattr(result, "prompt_tokens", 0) or 0)
            method = getattr(result, "method", "logprobs")  # or a server's "ranked-list" fallback
            used.score_methods[method] = used.score_methods.get(method, 0) + 1
        return results

    def generate(self, prompt: str, **kwargs) -> Generation | None:
        used = self.used
        start = time.perf_counter()
        used.calls += 1
        used.generate_calls += 1
        tick(f"LLM call {used.calls} (generating)")
        try:
            result = self.model.generate(prompt, **kwargs)
        except Exception as exc:
            used.errors.append(f"generate: {type(exc).__name__}: {exc}")
            return None
        finally:
            used.seconds += time.perf_counter() - start
        used.prompt_tokens += int(getattr(result, "prompt_tokens", 0) or 0)
        used.completion_tokens += int(getattr(result, "completion_tokens", 0) or 0)
        return result

    def reject(self, rejection: Rejection, where: str = "") -> None:
        used = self.used
        used.rejected += 1
        used.rejected_by_kind[rejection.kind] = used.rejected_by_kind.get(rejection.kind, 0) + 1
        if len(used.rejections) < MAX_REJECTIONS:
            used.rejections.append({**rejection.to_dict(), **({"where": where} if where else {})})

    def usage(self, seconds_total: float = 0.0, details: dict | None = None) -> LLMUsage:
        """What this run used, as ``plan.stats.llm``: a copy of the counts with the model named."""
        used = self.used
        return replace(
            used,
            backend=getattr(self.model, "name", "") or type(self.model).__name__,
            model=getattr(self.model, "model_id", None),
            adapter=getattr(self.model, "adapter", None),
            adapter_kind=self.adapter_kind,
            prompt=self.prompt,
            load_seconds=round(float(self.model.stats.extra.get("load_seconds", 0.0)), 4),
            seconds=round(used.seconds, 4),
            seconds_total=round(seconds_total, 4),
            rejected_by_kind=dict(used.rejected_by_kind),
            score_methods=dict(used.score_methods),
            rejections=list(used.rejections),
            errors=list(used.errors),
            details=dict(details or {}),
        )

    def to_dict(self) -> dict:
        return self.usage().to_dict()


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
    """One LLM planning run: problem, vocabulary, symbolic model, geometry, clock, accounting."""

    def __init__(self, problem: Problem, planner: str, backend, seed: int | None, time_limit: Deadline | float | None,
                 examples=None, verify_options=None, adapter: str | bool | None = None):  # fmt: skip
        """``adapter``: for the ``local`` backend, the LoRA adapter to load: a path, ``False``
        for none, or ``None`` (the default) for the domain's own (``<domain>/llm/adapter``)
        unless ``TAMP_LLM_ADAPTER=none``. A model with an adapter was trained on prompts
        without few-shot examples, so it gets none unless ``examples`` are given."""
        from tamp.llmplan.prompts import (FewShot, adapter_folder, adapter_kind, adapter_shows_goals, load_fewshot,
                                          trained_here)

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
        self.fewshot = load_fewshot(problem, examples)
        self.llm = LLMAccount(resolve_backend(backend, **_adapter_option(problem, backend, adapter)))
        self.adapted = bool(getattr(self.llm.model, "adapter", None))
        # an adapter trained only on instruction-alone next-skill prompts is not shown goal sets
        self.shows_goals = not self.adapted or adapter_shows_goals(adapter_folder(problem, self.llm.model.adapter))
        if self.adapted and examples is None:
            self.fewshot = FewShot(self.fewshot.header, [], self.fewshot.source)
        self.llm.prompt = (f"few-shot: {len(self.fewshot.examples)} examples ({self.fewshot.source or 'given'})"
                           if self.fewshot.examples else "zero-shot")  # fmt: skip
        self.llm.adapter_kind = adapter_kind(problem, getattr(self.llm.model, "adapter", None))
        self.own_adapter = trained_here(problem, getattr(self.llm.model, "adapter", None))
        self.objects = objects_of(problem)
        self.scene = getattr(problem, "initial_scene", None)
        self.ctx = None
        self.cache: dict = {}
        self.verifications = 0
        self.last_failure = None
        if self.scene is not None:
            from tamp.verify.context import GeometryContext, VerifyOptions

            options = verify_options or VerifyOptions()
            self.ctx = GeometryContext(self.scene, options, self.seed, self.deadline.child(options.time_limit))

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
        its content-free variant: the same prompt with the instruction left empty."""
        from tamp.llmplan import prompts

        relations = self.relations_text(node)
        prompt = prompts.build(self.fewshot, mode, self.objects, relations, self.problem.instruction or "", **kwargs)
        null = prompts.build(self.fewshot, mode, self.objects, relations, "", **kwargs) if normalize == "pmi" else None
        return prompt, null

    def option_values(self, mode: str, node: Node, options: list[str], normalize: str, **kwargs) -> list[float]:
        """One value per continuation option of the ``mode`` prompt (see :mod:`tamp.llmplan.decoding`)."""
        prompt, null = self.prompt_pair(mode, node, normalize, **kwargs)
        return option_values(self.llm, prompt, options, normalize, null)

    # -- geometry -------------------------------------------------------------------------
    def verify(self, steps: list[Step], scene=None, cache: dict | None = None):
        """Verification of ``steps`` from ``scene`` (default: the initial scene, with the run's
        prefix cache); None without a scene."""
        if self.ctx is None:
            return None
        from tamp.verify.verifier import Verification, verify

        # Each verification gets VerifyOptions.time_limit at most, and never more than the call has left.
        self.ctx.deadline = self.deadline.child(self.ctx.options.time_limit)
        self.verifications += 1
        if scene is None:
            scene, cache = self.scene, self.cache
        try:
            result = verify(self.ctx, scene, list(steps), cache)
        except Exception as exc:  # a proposal must not crash the planner; the reason is kept
            reason = str(exc) if isinstance(exc, TampError) else f"verifier error {type(exc).__name__}: {exc}"
            result = Verification(False, [], max(len(steps) - 1, 0), str(steps[-1]) if steps else None, reason)
        if not result.ok:
            self.last_failure = result
        return result

    def extend(self, node: Node, step: Step, backtrack: bool = False) -> Node | Rejection:
        """``node`` followed by ``step``: the symbolic successor, then geometric feasibility.

        ``backtrack=False``: the step alone is verified from the node's scene (the effect
        model of SayCan's greedy execution). ``backtrack=True``: the whole prefix is verified
        from the initial scene; the prefix cache makes that a continuation of the node's
        verified chain, and only when that fails is the whole prefix searched again (other
        grasps and placements earlier on). Either way the verified chain is cached under the
        new prefix, so the final verification of a plan continues from it.
        """
        nxt = self.symbolic.apply(node.symbolic, step)
        if isinstance(nxt, Rejection):
            return nxt
        steps = [*node.steps, step]
        if self.ctx is None:
            return Node(steps, nxt, None, [], node.score)
        if backtrack:
            v = self.verify(steps)
            chain = v.steps
        else:
            v = self.verify([step], scene=node.scene, cache=None)
            chain = [*node.chain, *v.steps]
        if not v.ok:
            why = v.message() if backtrack else f"{v.reason}"
            return Rejection(self.vocab.surface(step.skill, step.args), "infeasible", f"geometrically infeasible: {why}")
        self.cache.setdefault(tuple(steps), list(chain))
        return Node(steps, nxt, chain[-1].scene_after, chain, node.score)

    # -- the result -------------------------------------------------------------------------
    def goal_in_scene(self, plan: Plan) -> bool:
        """Whether the formal goal holds, by the predicate classifiers, in the scene ``plan``
        ends in (:func:`tamp.verify.outcome.final_state`, which ``tamp compare`` judges by
        too). Checked because a skill's symbolic effects can claim what its motion did not
        bring about: on the suite, a text2motion plan that validated left the classifiers
        without a goal atom, and ``tamp compare`` counted it a miss while the planner said solved."""
        from tamp.verify.outcome import final_state, goal_holds

        return goal_holds(self.problem, final_state(self.problem, plan))

    def finish(self, steps: list[Step], why_not: str = "", extra: dict | None = None, verified: Plan | None = None) -> Plan:
        """The plan: solved only when it verifies geometrically and reaches the formal goal.

        ``verified``: the same steps as already planned by :func:`tamp.verify.planner.plan_with_geometry`
        (which verified them in full from the initial scene); its replay data is kept instead
        of verifying a second time."""
        from tamp.validate import validate

        steps = [s for s in steps if s.skill != "done"]
        plan = Plan(list(steps), self.planner, False, PlanStatus.FAILED, why_not)
        verification = None
        valid = validate(self.problem, plan)
        reuse = (verified is not None and verified.solved and list(verified.steps) == steps
                 and (self.ctx is None or verified.geometry is not None))  # fmt: skip
        if self.ctx is not None and steps and valid.valid and not reuse:
            verification = self.verify(steps)
        geo_ok = self.ctx is None or not steps or reuse or (verification is not None and verification.ok)
        if valid.valid and geo_ok:
            plan.solved, plan.status, plan.reason = True, PlanStatus.SOLVED, ""
        elif not valid.valid:
            plan.status = PlanStatus.GOAL_NOT_REACHED
            plan.reason = (why_not + "; " if why_not else "") + f"the plan does not reach the goal: {valid.reason}"
        else:
            plan.status = PlanStatus.GEOMETRY_FAILED
            plan.reason = (why_not + "; " if why_not else "") + f"geometric verification failed at {verification.message()}"
        if not plan.solved:
            plan.steps = list(steps)  # the attempted plan, for inspection (not solved)
            plan.reason = understood(extra) + plan.reason
        plan.stats.llm = self.llm.usage(self.elapsed(), extra)
        if self.ctx is not None:
            from tamp.verify.planner import geometry_stats
            from tamp.verify.replay import replay_data

            if plan.solved and reuse:
                plan.geometry = verified.geometry
            elif plan.solved and verification is not None:
                plan.geometry = replay_data(self.ctx, verification)
            elif plan.solved:  # the empty plan of a goal that already holds
                plan.geometry = None
            if plan.solved and not self.goal_in_scene(plan):
                plan.solved, plan.status = False, PlanStatus.GOAL_NOT_REACHED
                plan.reason = (why_not + "; " if why_not else "") + (
                    "the plan validates symbolically, but the goal does not hold in its verified final scene "
                    "(by the predicate classifiers)")  # fmt: skip
            if reuse:  # the search's own verification: its counts, not this run's (unused) context
                plan.stats.geometry = verified.stats.geometry
                return plan
            last = verification if (verification is not None and not verification.ok) else self.last_failure
            plan.stats.geometry = geometry_stats(self.ctx, self.verifications, self.elapsed() - self.llm.used.seconds,
                                                 None if plan.solved else last)  # fmt: skip
        return plan
