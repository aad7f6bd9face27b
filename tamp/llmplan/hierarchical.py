"""Hierarchical (generate-then-verify) LLM planning: k whole plans, each verified geometrically.

The LLM writes ``k`` complete plans as Python lists of skills. Candidate i is generated
with temperature 0 for i = 0 and ``temperature`` afterwards, each with seed ``seed + i``
and the few-shot examples in a rotated order, so the k prompts differ even for a greedy
backend. Each plan is parsed (rejections recorded), simulated symbolically (cut at the
first step whose preconditions do not hold, which is recorded as a rejection), and the
rest verified geometrically from the initial scene. The first plan that verifies and
reaches the problem's goal is returned; otherwise the candidate with the longest
geometrically verified prefix, unsolved, with the reason.
"""

from __future__ import annotations

from tamp.llm.base import LanguageModel
from tamp.model import Problem
from tamp.plan import Plan, Step
from tamp.planning import register_planner
from tamp.llmplan import prompts
from tamp.llmplan.common import Run
from tamp.llmplan.parsing import DONE, Rejection


@register_planner("hierarchical")
def hierarchical(
    problem: Problem,
    backend: str | LanguageModel = "local",
    seed: int | None = 0,
    time_limit: float | None = 120.0,
    max_steps: int = 12,
    top_k: int = 3,
    temperature: float = 0.7,
    max_tokens: int = 160,
    examples=None,
) -> Plan:
    """``top_k`` (k) whole plans proposed by the LLM; the first feasible one (see the module docstring)."""
    run = Run(problem, "hierarchical", backend, seed, time_limit, examples)
    n = len(run.fewshot.examples)
    candidates: list[dict] = []
    best: tuple[int, list[Step], str] | None = None  # (verified prefix length, steps, reason)
    for i in range(max(1, int(top_k))):
        if run.out_of_time():
            break
        order = [(j + i) % n for j in range(n)] if n else None
        node = run.root()
        prompt = prompts.build(run.fewshot, "plan", run.objects, run.relations_text(node), problem.instruction or "",
                               order=order)  # fmt: skip
        gen = run.llm.generate(prompt, max_tokens=max_tokens, stop=["\n"], temperature=0.0 if i == 0 else temperature,
                               seed=run.seed + i)  # fmt: skip
        if gen is None:
            break
        parsed = run.vocab.parse_skill_list("[" + gen.text, allow_done=True)
        for r in parsed.rejections:
            run.llm.reject(r, f"candidate {i + 1}")
        steps: list[Step] = []
        state = run.symbolic.init
        cut = ""
        for step in parsed.items:
            if step.skill == DONE:
                break
            if len(steps) >= max_steps:
                cut = f"cut at max_steps={max_steps}"
                break
            nxt = run.symbolic.apply(state, step)
            if isinstance(nxt, Rejection):
                run.llm.reject(nxt, f"candidate {i + 1}, step {len(steps) + 1}")
                cut = f"step {len(steps) + 1}: {nxt.reason}"
                break
            steps.append(step)
            state = nxt
        info = {"text": gen.text[:300], "steps": [str(s) for s in steps], "cut": cut}
        candidates.append(info)
        if not steps:
            info["verified_prefix"] = 0
            continue
        if run.ctx is not None:
            v = run.verify(steps)
            verified = len(steps) if v.ok else (v.failed_step or 0)
            reason = "" if v.ok else f"geometric verification failed at {v.message()}"
        else:
            verified, reason = len(steps), ""
        info["verified_prefix"] = verified
        if verified == len(steps):
            plan = run.finish(steps, "", {"candidates": candidates})
            if plan.solved:
                return plan
            reason = plan.reason
        info["reason"] = reason or cut
        if best is None or verified > best[0]:
            best = (verified, steps, reason or cut)
    if best is None:
        return run.finish([], f"none of the {len(candidates)} proposed plans parsed into applicable skills",
                          {"candidates": candidates})  # fmt: skip
    verified, steps, reason = best
    why = f"no proposed plan is feasible and reaches the goal; the best verified {verified} of {len(steps)} steps ({reason})"
    return run.finish(steps, why, {"candidates": candidates})
