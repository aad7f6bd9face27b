"""SayCan (Ahn et al. 2022): the next skill maximises p_LLM(skill | prompt) x p_affordance(skill | scene).

At each step every ground skill whose symbolic preconditions hold, plus ``done()``, is an
option. One batched ``score`` call gives each option's log-likelihood as the continuation
of the prompt; the softmax over the options is p_LLM. p_affordance is, by default, the
geometric feasibility of the skill from the current scene: the skill is verified (its
sampler and check, with the verifier's per-step sample budget) as the continuation of the
verified plan so far, 1.0 if feasible, else 0.0. A learned model can replace it:
``affordance=fn(problem, scene, step) -> float in [0, 1]``; a step it picks is still
verified before it is executed, and one that fails is ruled out (affordance 0) and the next
best is chosen. Affordances are evaluated lazily, best p_LLM first, and
the search stops as soon as no later option can beat the best product (exact, since
p_affordance <= 1).

``done()`` has a value function too (``done_value="goals"``, the default): the posterior
mass of the goal sets decoded from the instruction (:func:`tamp.llm.planners.belief.goal_belief`,
once per run) that hold in the current scene, so the task ends where the instruction is
believed met. SayCan's value functions say whether a skill can succeed from the scene; the
success of ``done()`` is the task's. ``done_value="model"`` leaves ``done()`` to p_LLM alone,
as in the paper: on domains the adapter never saw, the model picks it mid-task (the dev set
of ``benchmarks/llm_new_domains.py``, normalize=pmi: 67 of the 75 failures).

**Pruning and commitment** (``prune``; a departure from the paper, which ``prune="none"``
keeps). With a goal belief, the options at each step are those of text2motion's search
(:class:`~tamp.llm.planners.pruning.Pruner` against the first predicted set): a skill after
which that set is more symbolic steps away than the plan has left is not offered, and one that
undoes the path is offered only when none of the others is feasible; and the loop commits,
ending where the first set holds, as text2motion's search ends. Without them, on the held-out
8 set of ``benchmarks/llm_new_domains.py`` the model wandered until the step limit (18 of its
36 failures) or the time limit (17).

The chosen skill is executed in the effect model: the next scene is the verified scene
after the step. The loop ends when ``done()`` wins, at ``max_steps``, or at the time limit;
the plan is returned as solved only if it passes full geometric verification and reaches
the problem's goal.
"""

from __future__ import annotations

import math
from typing import Callable

from tamp.deadline import Deadline
from tamp.llm.backends.base import LanguageModel
from tamp.model import Problem
from tamp.plan import Plan, Step
from tamp.planning import register_planner
from tamp.llm.planners import prompts
from tamp.llm.planners.common import Run, learned_score
from tamp.llm.planners.probability import softmax
from tamp.llm.planners.belief import GoalBelief, check_done_value, done_belief, goal_pruner, out_of_reach, step_limit
from tamp.llm.planners.decoding import GOAL_NORMALIZATIONS, GOAL_NORMALIZE, check_normalize, resolve_normalize
from tamp.llm.planners.grounding import LEXICAL_WEIGHT
from tamp.llm.planners.parsing import DONE, Rejection
from tamp.llm.planners.pruning import check_prune
from tamp.llm.planners.state import Node


@register_planner("saycan")
def saycan(
    problem: Problem,
    backend: str | LanguageModel = "local",
    seed: int | None = None,
    time_limit: Deadline | float | None = 120.0,
    max_steps: int | None = None,
    affordance: Callable | None = None,
    normalize: str = GOAL_NORMALIZE,
    examples=None,
    adapter: str | bool | None = None,
    done_value: str = "goals",
    lexical: float = LEXICAL_WEIGHT,
    prune: str = "budget",
) -> Plan:
    """SayCan: greedy skill selection by p_LLM x p_affordance (see the module docstring).

    ``normalize``: ``"auto"`` (the default: ``"sum"``, the summed log-probability, under the
    domain's own adapter trained on its templates, where it measured best, ``benchmarks/llm_planning.py --normalize
    mean,sum,pmi``; ``"pmi"`` elsewhere: 32 of the 107 dev rows of
    ``benchmarks/llm_new_domains.py`` against 15), ``"sum"``, ``"mean"`` (per-token mean) or
    ``"pmi"`` (see :mod:`tamp.llm.planners.decoding`). ``done_value``: ``"goals"`` or ``"model"``
    (the module docstring); ``lexical``: the goal decoder's lexical prior
    (:mod:`tamp.llm.planners.grounding`); ``max_steps``: by default :func:`step_limit`;
    ``prune``: ``"budget"`` (the default), ``"dead-ends"`` or ``"none"`` (the module docstring;
    the modes of :class:`~tamp.llm.planners.pruning.Pruner`).
    """
    check_normalize(normalize, GOAL_NORMALIZATIONS)
    check_done_value(done_value)
    check_prune(prune, "saycan")
    run = Run(problem, "saycan", backend, seed, time_limit, examples, adapter=adapter)
    normalize = resolve_normalize(normalize, run.session.own_templates)
    extra = {"normalize": normalize, "done_value": done_value}
    belief = done_belief(run, done_value, lexical, extra)
    extra["max_steps"] = max_steps = step_limit(run, max_steps, belief, prune)
    pruner = goal_pruner(run, belief, prune, max_steps)
    commit = pruner is not None  # (a pruner has a belief) done() where the first set holds, as text2motion ends
    extra["prune"] = prune
    node = run.root()
    trace: list[dict] = []
    why = ""
    for depth in range(max_steps):
        if run.out_of_time():
            why = f"{run.deadline.describe()} reached"
            break
        if commit and belief.met(node.relations(run.problem, run.symbolic)):
            why = f"the first predicted goal set holds after {len(node.steps)} step{'s' * (len(node.steps) != 1)}"
            break
        applicable = run.symbolic.applicable(node.symbolic)
        tiers = (pruner.tiers(node, applicable, depth) or [[]]) if pruner is not None else [applicable]
        for tier in tiers:  # the deferred (undoing) skills only when none of the kept is feasible
            chosen, best_node, entry = _step(run, node, tier, normalize, affordance, belief)
            trace.append(entry)
            if chosen is not None or entry.get("failed"):
                break
        if entry.get("failed"):
            why = entry.pop("failed")
            break
        if chosen is None:
            why = out_of_reach(pruner, max_steps - depth, node.symbolic) or "no option is feasible"
            break
        if chosen.skill == DONE:
            why = f"chose done() after {len(node.steps)} step{'s' * (len(node.steps) != 1)}"
            break
        node = best_node
    else:
        why = f"step limit of {max_steps} reached without done()"
        if commit and belief.met(node.relations(run.problem, run.symbolic)):  # its last step reached the set
            why = f"the first predicted goal set holds after {len(node.steps)} steps"
    if pruner is not None:
        extra["pruned"] = dict(pruner.counts)
    return run.finish(node.steps, why, {"trace": trace, **extra})


def _step(run: Run, node: Node, applicable: list[Step], normalize: str, affordance: Callable | None,
          belief: GoalBelief | None) -> tuple[Step | None, Node | None, dict]:  # fmt: skip
    """One SayCan decision at ``node`` among ``applicable`` and ``done()``: (the chosen step,
    None when no option is feasible; its verified successor; the trace entry, with
    ``"failed"`` when the language model gave no score)."""
    executed = run.executed_text(node)
    texts = [run.vocab.surface(s.skill, s.args) for s in applicable]
    scored = prompts.next_options(executed, texts, done=True)  # done() last, where it may be chosen
    options = [*applicable, *[Step(DONE)] * (len(scored) - len(applicable))]
    texts += [run.vocab.surface(DONE, ())] * (len(scored) - len(applicable))
    values = run.option_values("plan", node, scored, normalize, executed=executed)
    if not any(math.isfinite(v) for v in values):
        why = "the language model failed: " + (run.llm.used.errors[-1] if run.llm.used.errors else "?")
        return None, None, {"step": len(node.steps) + 1, "failed": why}
    p_llm = softmax(values)
    order = sorted(range(len(options)), key=lambda i: -p_llm[i])
    best, best_score, best_node, evaluated = _choose(run, node, options, texts, p_llm, order, affordance, belief)
    feasible = best is not None and best_score > 0.0
    entry = {
        "step": len(node.steps) + 1,
        "options": len(options),
        "p_llm": {texts[i]: round(p_llm[i], 4) for i in order[:5]},
        "affordance": evaluated,
        "chosen": texts[best] if feasible else None,
    }  # fmt: skip
    return (options[best] if feasible else None), best_node, entry


def _choose(run: Run, node: Node, options: list[Step], texts: list[str], p_llm: list[float], order: list[int],
            affordance: Callable | None,
            belief: GoalBelief | None) -> tuple[int | None, float, Node | None, dict[str, float]]:  # fmt: skip
    """The option maximising p_LLM x p_affordance, affordances evaluated lazily, best p_LLM
    first (see the module doc): (its index, its product, its verified successor, the
    affordances evaluated by option text). ``done()``'s is ``belief``'s mass held at ``node``
    (1 without a belief)."""
    evaluated: dict[str, float] = {}
    known: dict[int, tuple[float, Node | None]] = {}  # option -> (affordance, verified successor)

    def afford(i: int) -> tuple[float, Node | None]:
        if i not in known:
            step = options[i]
            if step.skill == DONE:
                known[i] = (1.0 if belief is None else belief.mass(node.relations(run.problem, run.symbolic)), node)
            elif affordance is not None:
                known[i] = (learned_score(run, affordance, node, step), None)
            else:
                nxt = run.extend(node, step)
                if isinstance(nxt, Rejection):
                    run.llm.reject(nxt, f"step {len(node.steps) + 1}: affordance")
                known[i] = (0.0, None) if isinstance(nxt, Rejection) else (1.0, nxt)
            evaluated[texts[i]] = round(known[i][0], 3)
        return known[i]

    while True:
        best, best_score, best_node = None, -1.0, None
        for i in order:
            if p_llm[i] <= best_score:  # affordance <= 1: no later option can win
                break
            aff, nxt = afford(i)
            if p_llm[i] * aff > best_score:
                best, best_score, best_node = i, p_llm[i] * aff, nxt
        if best is None or best_score <= 0.0 or best_node is not None:
            return best, best_score, best_node, evaluated
        # chosen by a learned affordance: verified before it is executed; a failure
        # rules the option out (affordance 0) and the next best is chosen
        best_node = run.extend(node, options[best])
        if not isinstance(best_node, Rejection):
            return best, best_score, best_node, evaluated
        run.llm.reject(best_node, f"step {len(node.steps) + 1}: execution")
        known[best] = (0.0, None)
        evaluated[texts[best]] = 0.0
