"""LLM+P (Liu et al. 2023): the language model translates the instruction into goal sets,
the project's breadth-first search with geometric verification plans to them.

1. **Goal translation.** Goal sets are structured-decoded over the ground task's facts
   (:mod:`tamp.llm.planners.decoding`): only well-formed atoms over known objects, in sets some
   reachable state satisfies, in order of expected success (:mod:`tamp.llm.planners.decoding`:
   a set ranks above the decoded sets it contains, since reaching it reaches them too,
   unless it has less than half their mass).
2. **Planning.** For each predicted set in order, BFS over skills to a state where the set
   holds, each candidate plan verified geometrically (:func:`tamp.verify.planner.plan_with_geometry`);
   a set that cannot be planned (unreachable, or no candidate verifies) passes to the next.
3. **The check.** The plan is returned as solved only when it also reaches the problem's
   formal goal (``tamp.validate``); the planner itself never reads that goal.
"""

from __future__ import annotations

from dataclasses import replace

from tamp.deadline import Deadline
from tamp.llm.backends.base import LanguageModel
from tamp.model import Problem
from tamp.plan import Plan
from tamp.planning import PLANNERS, register_planner
from tamp.llm.planners.common import Run
from tamp.llm.planners.grounding import LEXICAL_WEIGHT
from tamp.llm.planners.decoding import (COVER_COST, GOAL_NORMALIZATIONS, GOAL_NORMALIZE, MISS_COST, check_copy_atoms, check_normalize,
                                   goal_formula, predict_goal_sets)


@register_planner("llmp")
def llmp(
    problem: Problem,
    backend: str | LanguageModel = "local",
    seed: int | None = None,
    time_limit: Deadline | float | None = 120.0,
    normalize: str = GOAL_NORMALIZE,
    beam: int = 2,
    top_k: int = 3,
    examples=None,
    adapter: str | bool | None = None,
    miss_cost: float = MISS_COST,
    copy_atoms: bool = True,
    lexical: float = LEXICAL_WEIGHT,
    cover: float = COVER_COST,
) -> Plan:
    """LLM+P: predicted goal sets (``top_k`` of them, ``beam`` wide), planned by BFS with
    geometric verification (see the module docstring). ``miss_cost``: what a set pays per
    named object it leaves out (:func:`tamp.llm.planners.decoding.decode_goal_sets`);
    ``copy_atoms``: what the instruction says outright constrains the sets: the atoms it
    writes out (those after ``not`` are kept false), the counts it puts on a type and the
    objects it lists (:func:`tamp.llm.planners.instruction.read_constraints`); ``lexical``: the
    lexical prior's weight (:mod:`tamp.llm.planners.grounding`, 0 turns it off); ``cover``: what a
    set pays per request of the instruction it leaves unmet; ``normalize``:
    ``auto`` (:data:`tamp.llm.planners.decoding.GOAL_NORMALIZE`), ``sum``, ``mean`` or ``pmi``."""
    check_normalize(normalize, GOAL_NORMALIZATIONS)
    check_copy_atoms(copy_atoms)
    run = Run(problem, "llmp", backend, seed, time_limit, examples, adapter=adapter)
    decoded = predict_goal_sets(run, normalize=normalize, beam=beam, top=top_k, miss_cost=miss_cost,
                                copy_atoms=copy_atoms, lexical=lexical, cover=cover)  # fmt: skip
    predicted = [sorted(run.vocab.atom_surface(a) for a in g) for g in decoded.sets]
    extra = {"predicted_goals": predicted, "goal_scores": [round(s, 3) for s in decoded.scores],
             "goal_expected_success": [round(v, 3) for v in decoded.values],
             "normalize": decoded.normalize, "lexical": lexical, "cover": cover,
             "decoding": "structured"}  # fmt: skip
    if decoded.forbidden:
        extra["forbidden"] = sorted(run.vocab.atom_surface(a) for a in decoded.forbidden)
    why = "no goal set was decoded" + (f" ({run.llm.used.errors[-1]})" if run.llm.used.errors else "")
    for i, goal in enumerate(decoded.sets):
        if run.out_of_time():
            why = f"{run.deadline.describe()} reached after {i} of {len(decoded.sets)} predicted goal sets"
            break
        # the remaining sets share what is left: a wrong set cannot use up the whole budget
        share = run.deadline.child(fraction=1 / (len(decoded.sets) - i))
        target = replace(problem, goal=goal_formula(goal, decoded.forbidden))
        found = PLANNERS.get("bfs")(target, time_limit=share, seed=run.seed)
        extra.setdefault("attempts", []).append({"goal": predicted[i], "status": found.status, "reason": found.reason})
        if found.solved:
            extra["chosen_goal"] = predicted[i]
            return run.finish(found.steps, "", extra, verified=found)
        why = f"no predicted goal set could be planned (the last: {found.reason})"
    return run.finish([], why, extra)
