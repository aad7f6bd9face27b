"""Hierarchical (propose-then-verify) LLM planning: k whole plans, each verified geometrically.

The LLM proposes ``k`` complete plans by structured decoding: a beam search over the
symbolic model in which every step is a choice among the ground skills whose preconditions
hold (or ``done()``), scored by the model as the continuation of the plan list written so
far (:mod:`tamp.llm.planners.decoding`). Plans are ranked by their log-softmax probability per
decision (steps and ``done()``), and the search stops once ``k`` finished plans beat every
open one per step (one, for a problem without a scene: its best proposal is its answer). No
proposal can be malformed or symbolically inapplicable. The proposals are verified
geometrically from the initial scene, best first; the first that verifies is returned (the
formal goal then decides ``solved``, and never which proposal is chosen), otherwise the one
with the longest geometrically verified prefix, unsolved, with the reason.

``done_value="goals"`` (the default), as in :mod:`tamp.llm.planners.saycan`: a proposal
ends only where a goal set decoded from the instruction holds, its ``done()`` scored by the
log of the posterior mass held there, and with ``prune`` (``"budget"``, the default) the
beam offers only the skills after which the first predicted set stays within the steps left
(undoing ones only where nothing else applies), and a proposal commits, ending, where that set
holds (:class:`~tamp.llm.planners.pruning.Pruner`, as in text2motion's search).
``done_value="model"`` with ``prune="none"`` leaves the end of a plan to the model alone: on
the held-out 8 set of ``benchmarks/llm_new_domains.py`` (30 s a run) 53 of its 58 failures
were the time limit, the beam having ended no plan with ``done()``.
"""

from __future__ import annotations

import math

from tamp.deadline import Deadline
from tamp.llm.backends.base import LanguageModel
from tamp.model import Problem
from tamp.plan import Plan, Step
from tamp.planning import register_planner
from tamp.llm.planners import prompts
from tamp.llm.planners.common import Run
from tamp.llm.planners.probability import log_softmax
from tamp.llm.planners.belief import GoalBelief, check_done_value, done_belief, goal_pruner, out_of_reach, step_limit
from tamp.llm.planners.decoding import (GOAL_NORMALIZATIONS, GOAL_NORMALIZE, check_normalize, option_values_many,
                                   resolve_normalize)
from tamp.llm.planners.grounding import LEXICAL_WEIGHT
from tamp.llm.planners.pruning import Pruner, check_prune
from tamp.llm.planners.state import Node


def decode_plans(run: Run, width: int, max_steps: int, normalize: str, belief: GoalBelief | None = None,
                 pruner: Pruner | None = None,
                 enough: int | None = None) -> list[tuple[float, list[Step]]]:  # fmt: skip
    """Up to ``width`` whole plans (score, steps), best first, by beam search over skills,
    ending once ``enough`` (default ``width``) finished plans beat every open one.
    With a ``belief``, ``done()`` also scores the log of its mass held where the plan ends
    (a plan ends only where a predicted goal set holds); a ``pruner`` removes the skills
    after which its set is out of reach, and offers the undoing ones only where nothing else is."""
    prompt, null = run.prompt_pair("plan", run.root(), normalize)
    needed = max(1, min(width, enough or width))
    live: list[tuple[float, int, list[Step]]] = [(0.0, run.symbolic.init, [])]
    finished: list[tuple[float, list[Step]]] = []
    for depth in range(max_steps + 1):
        if run.out_of_time():
            break
        grown = []
        applicables, asked = [], []  # every live plan's next options, scored in one pass
        for score, state, steps in live:
            if pruner is not None and belief is not None and belief.met(run.symbolic.atoms(state)):
                finished.append((score, steps))  # commits where the first predicted set holds
                applicables.append(None)
                asked.append(None)
                continue
            executed = [run.vocab.surface(s.skill, s.args) for s in steps]
            applicable = run.symbolic.applicable(state) if depth < max_steps else []
            if pruner is not None:
                applicable = next(iter(pruner.tiers(Node(steps, state, None, []), applicable, depth)), [])
            options = prompts.next_options(executed, [run.vocab.surface(s.skill, s.args) for s in applicable])
            tail = ", ".join(repr(e) for e in executed)  # what build(..., executed=) appends
            applicables.append(applicable)
            asked.append((prompt + tail, options, None if null is None else null + tail))
        answers = iter(option_values_many(run.llm, [a for a in asked if a is not None], normalize))
        for (score, state, steps), applicable, question in zip(live, applicables, asked):
            if question is None:
                continue
            options, values = question[1], log_softmax(next(answers))
            for i in sorted(range(len(options)), key=lambda j: -values[j])[:width]:
                if not math.isfinite(values[i]):
                    continue
                if i == len(applicable):  # done()
                    held = 1.0 if belief is None else belief.mass(run.symbolic.atoms(state))
                    if held > 0.0:
                        finished.append((score + values[i] + math.log(held), steps))
                else:
                    grown.append((score + values[i], run.symbolic.apply(state, applicable[i]), [*steps, applicable[i]]))
        live = sorted(grown, key=lambda h: -h[0])[:width]
        finished.sort(key=lambda h: -per_step(h))
        if not live or (len(finished) >= needed and per_step(finished[needed - 1]) >= max(per_step(h) for h in live)):
            break  # the open plans already score worse per step than the best `needed` finished ones
    return [(per_step(h), h[1]) for h in finished[:width]]


def per_step(hypothesis) -> float:
    """A plan's log-probability per decision (its steps and ``done()``): a total would favour
    plans that stop early, since every step adds a factor below 1."""
    return hypothesis[0] / (len(hypothesis[-1]) + 1)


@register_planner("hierarchical")
def hierarchical(
    problem: Problem,
    backend: str | LanguageModel = "local",
    seed: int | None = None,
    time_limit: Deadline | float | None = 120.0,
    max_steps: int | None = None,
    top_k: int = 3,
    normalize: str = GOAL_NORMALIZE,
    examples=None,
    adapter: str | bool | None = None,
    done_value: str = "goals",
    lexical: float = LEXICAL_WEIGHT,
    prune: str = "budget",
) -> Plan:
    """``top_k`` (k) whole plans proposed by the LLM; the first feasible one (see the module
    docstring). ``normalize``, ``done_value``, ``lexical``, ``max_steps`` and ``prune`` as in
    :func:`tamp.llm.planners.saycan.saycan`."""
    check_normalize(normalize, GOAL_NORMALIZATIONS)
    check_done_value(done_value)
    check_prune(prune, "hierarchical")
    run = Run(problem, "hierarchical", backend, seed, time_limit, examples, adapter=adapter)
    normalize = resolve_normalize(normalize, run.session.own_templates)
    candidates: list[dict] = []
    extra = {"candidates": candidates, "normalize": normalize, "decoding": "structured", "done_value": done_value}
    belief = done_belief(run, done_value, lexical, extra)
    extra["max_steps"] = max_steps = step_limit(run, max_steps, belief, prune)
    extra["prune"] = prune
    pruner = goal_pruner(run, belief, prune, max_steps)
    best: tuple[int, list[Step], str] | None = None  # (verified prefix length, steps, reason)
    enough = None if run.geometry is not None else 1  # without a scene the best proposal is the answer
    proposed = decode_plans(run, max(1, int(top_k)), max_steps, normalize, belief, pruner, enough)
    if pruner is not None:
        extra["pruned"] = dict(pruner.counts)
    for score, steps in proposed:
        info = {"steps": [str(s) for s in steps], "score": round(score, 3)}
        candidates.append(info)
        if run.out_of_time():
            info["reason"] = "not verified: time limit reached"
            break
        v = run.verify(steps) if run.geometry is not None and steps else None
        verified = len(steps) if v is None or v.ok else (v.failed_step or 0)
        reason = "" if v is None or v.ok else f"geometric verification failed at {v.message()}"
        info["verified_prefix"] = verified
        if verified == len(steps):  # the best-scored plan that is feasible is the answer
            return run.finish(steps, "", extra)
        info["reason"] = reason
        if best is None or verified > best[0]:
            best = (verified, steps, reason)
    if best is None:
        why = "the language model proposed no plan"
        if run.llm.used.errors:
            why += f" ({run.llm.used.errors[-1]})"
        elif reason := out_of_reach(pruner, max_steps, run.symbolic.init):
            why = reason
        elif run.out_of_time():  # the beam had not ended a plan when the clock ran out
            why += f": {run.deadline.describe()} reached before a decoded plan ended with done()"
        return run.finish([], why, extra)
    verified, steps, reason = best
    why = f"no proposed plan is geometrically feasible; the best verified {verified} of {len(steps)} steps ({reason})"
    return run.finish(steps, why, extra)
