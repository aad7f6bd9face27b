"""SayCan (Ahn et al. 2022): the next skill maximises p_LLM(skill | prompt) x p_affordance(skill | scene).

At each step every ground skill whose symbolic preconditions hold, plus ``done()``, is an
option. One batched ``score`` call gives each option's log-likelihood as the continuation
of the prompt; the softmax over the options is p_LLM. p_affordance is, by default, the
geometric feasibility of the skill from the current scene: the skill is verified (its
sampler and check, with the verifier's per-step sample budget) as the continuation of the
verified plan so far, 1.0 if feasible, else 0.0. A learned model can replace it:
``affordance=fn(problem, scene, step) -> float in [0, 1]``; a step it picks is still
verified before it is executed. Affordances are evaluated lazily, best p_LLM first, and
the search stops as soon as no later option can beat the best product (exact, since
p_affordance <= 1).

The chosen skill is executed in the effect model: the next scene is the verified scene
after the step. The loop ends when ``done()`` wins, at ``max_steps``, or at the time limit;
the plan is returned as solved only if it passes full geometric verification and reaches
the problem's goal.
"""

from __future__ import annotations

import math
from typing import Callable

from tamp.errors import TampError
from tamp.llm.base import LanguageModel
from tamp.model import Problem
from tamp.plan import Plan, Step
from tamp.planning import register_planner
from tamp.llmplan import prompts
from tamp.llmplan.common import Run, option_logprobs, softmax
from tamp.llmplan.parsing import DONE, Rejection


@register_planner("saycan")
def saycan(
    problem: Problem,
    backend: str | LanguageModel = "local",
    seed: int | None = 0,
    time_limit: float | None = 120.0,
    max_steps: int = 12,
    affordance: Callable | None = None,
    normalize: str = "mean",
    examples=None,
) -> Plan:
    """SayCan: greedy skill selection by p_LLM x p_affordance (see the module docstring).

    ``normalize``: ``"mean"`` (per-token mean log-probability, the default: summed
    log-likelihoods favour short options such as ``done()``) or ``"sum"``.
    """
    if normalize not in ("mean", "sum"):
        raise TampError(f"normalize must be 'mean' or 'sum', not {normalize!r}")
    run = Run(problem, "saycan", backend, seed, time_limit, examples)
    node = run.root()
    trace: list[dict] = []
    why = ""
    for _ in range(max_steps):
        if run.out_of_time():
            why = f"time limit of {time_limit:g} s reached"
            break
        options = [*run.symbolic.applicable(node.symbolic), Step(DONE)]
        texts = [run.vocab.surface(s.skill, s.args) for s in options]
        executed = run.executed_text(node)
        prompt = prompts.build(run.fewshot, "plan", run.objects, run.relations_text(node), problem.instruction or "",
                               executed=executed)  # fmt: skip
        scored = prompts.next_options(executed, texts[:-1], done=True)  # done() last
        result = run.llm.score(prompt, scored)
        if result is None:
            why = "the language model failed: " + (run.llm.errors[-1] if run.llm.errors else "?")
            break
        p_llm = softmax(option_logprobs(result, scored, normalize))
        order = sorted(range(len(options)), key=lambda i: -p_llm[i])
        best, best_score, best_node = None, -1.0, None
        evaluated = {}
        for i in order:
            if p_llm[i] <= best_score:  # affordance <= 1: no later option can win
                break
            step = options[i]
            if step.skill == DONE:
                aff, nxt = 1.0, node
            elif affordance is not None:
                try:
                    aff = float(affordance(problem, node.scene, step))
                    aff = min(max(aff, 0.0), 1.0) if math.isfinite(aff) else 0.0
                except Exception as exc:  # a broken learned model must not end the run
                    run.llm.errors.append(f"affordance: {type(exc).__name__}: {exc}")
                    aff = 0.0
                nxt = None
            else:
                nxt = run.extend(node, step)
                aff = 0.0 if isinstance(nxt, Rejection) else 1.0
                if isinstance(nxt, Rejection):
                    run.llm.reject(nxt, f"step {len(node.steps) + 1}: affordance")
            evaluated[texts[i]] = round(aff, 3)
            if p_llm[i] * aff > best_score:
                best, best_score, best_node = i, p_llm[i] * aff, nxt
        trace.append({
            "step": len(node.steps) + 1,
            "options": len(options),
            "p_llm": {texts[i]: round(p_llm[i], 4) for i in order[:5]},
            "affordance": evaluated,
            "chosen": texts[best] if best is not None else None,
        })  # fmt: skip
        if best is None or best_score <= 0.0:
            why = "no option is feasible"
            break
        if options[best].skill == DONE:
            break
        if best_node is None:  # chosen by a learned affordance: verify before executing
            best_node = run.extend(node, options[best])
            if isinstance(best_node, Rejection):
                run.llm.reject(best_node, f"step {len(node.steps) + 1}: execution")
                why = f"the chosen skill failed verification: {best_node.reason}"
                break
        node = best_node
    else:
        why = f"step limit of {max_steps} reached without done()"
    return run.finish(node.steps, why, {"trace": trace, "normalize": normalize})
