"""Text2Motion (Lin et al. 2023): LLM task planning interleaved with geometric feasibility.

1. **Goal prediction.** Goal predicate sets are structured-decoded from the instruction,
   the objects and their relationships (:mod:`tamp.llm.planners.decoding`): atom by atom over
   the ground task's facts, in sets some reachable state satisfies, so every predicted set
   is well formed; they are ranked by expected success (a set above the sets it contains,
   unless it is a long shot beside them). The formal goal (``problem.goal``) is never read here; it is only used
   at the very end, by ``tamp.validate``, to decide whether the returned plan is solved.
2. **Search.** Each beam node proposes its top-k next skills. ``proposal="score"`` (the
   default) scores every symbolically applicable skill in one batched ``score`` call and
   takes the k most likely (S_llm = softmax probability); ``proposal="generate"`` lets the
   LLM write a list of k skills, which are parsed and checked (unknown skills, objects,
   wrong types, unmet preconditions are rejected), S_llm = 1/rank. Each candidate gets
   S_geo = geometric feasibility of the whole prefix (the prefix plus the skill is verified
   from the initial scene; the verifier's prefix cache makes that an extension of the
   node's verified chain). Nodes are ranked by the accumulated log(S_llm x S_geo); the best
   ``beam`` survive. The successor scene is the verified scene after the step. When none of
   a node's k proposals is feasible (``proposal="score"``), the next ones in S_llm order are
   verified until one is: a dead end only when no applicable skill is feasible (measured on
   the suite: "put every box on the rack" was lost when the model's top 3 after picking the
   hook were all infeasible).
3. **Shooting first** (``shooting="first"``, the default with the domain's own templated adapter;
   Text2Motion's *hybrid* planner):
   before the search, the LLM decodes ``top_k`` whole plans (as the ``hierarchical``
   planner does); the best-scored one that verifies geometrically and ends where the first
   predicted goal set holds is returned, and the search runs only when none does.
   Measured on the instruction suites with the committed adapters (2026-12-15, docs/experiments.md): 70
   of 112 rows instead of 68 (te-s6, bl-v6, bl-l6 gained: the whole-plan model also does
   what an incomplete predicted set left out; te-l3 lost, its search running on after
   shooting's geometric samples), and the six tasks x 10 seeds 98% -> 100%.
   ``shooting="fallback"`` (shoot only when the search fails) changed no suite row, since
   where the search misses the first set the shot plans miss it too; ``"none"`` is the
   search alone, the default (``"auto"``) under the general adapter: on the 60 rows of
   held-out 6 (2026-12-25, docs/llm-new-domains.md) it solved the same 41 rows as
   ``"first"``, with a median of 8.73 s instead of 10.09 s.
4. **Termination.** The search ends at the best-scored node where the first predicted goal
   set (by expected success) holds in its scene, by the predicate classifiers (without a
   scene: in the symbolic state). A predicted set contained in a better-ranked one is
   dropped first: reaching it would end the search before the better prediction holds.
   When the search stops without reaching the first set (step or time limit, no feasible
   proposal), it returns the node where the predicted sets that hold carry the most
   posterior mass, if any holds somewhere. The returned plan is then verified in full and
   checked against the formal goal, which decides ``solved`` and never steers the search.
5. **Broadening** (``retry_beam``). Where the greedy search (``beam`` 1) ends without
   reaching the first predicted set, a second search from the root keeps ``retry_beam``
   nodes per depth (the verifier's prefix cache makes its shared prefixes free); its node
   that reaches the set is returned, or its fallback when that holds more posterior mass. A
   run the greedy search solves is unchanged, which a wider first search is not (docs/experiments.md,
   *A wider text2motion beam*).
6. **Pruning** (``prune``, :mod:`tamp.llm.planners.pruning`). Before a proposal is verified, the
   symbolic model says whether it can still lead to the first predicted set: with
   ``"budget"`` (the default) a proposal after which that set is more symbolic steps away
   than the search has left is skipped (sound: geometry only adds steps); one that returns
   to a symbolic state the path has left (``pick(red)`` then ``place(red, rack)`` where red
   was) is verified last, only when nothing else at the node is feasible, unless a
   geometry-only step (``pull``) came between. ``"dead-ends"`` skips only proposals after
   which the set is unreachable, and defers undoing ones; ``"none"``
   is the search as Text2Motion's paper has it.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Callable

from tamp.errors import TampError
from tamp.deadline import Deadline
from tamp.llm.backends.base import LanguageModel
from tamp.model import Problem
from tamp.plan import Plan
from tamp.planning import register_planner
from tamp.llm.planners import prompts
from tamp.llm.planners.common import Run, learned_score
from tamp.llm.planners.probability import softmax
from tamp.llm.planners.grounding import LEXICAL_WEIGHT
from tamp.llm.planners.belief import GoalBelief, goal_belief, held_mass, step_budget
from tamp.llm.planners.decoding import GOAL_NORMALIZATIONS, GOAL_NORMALIZE, MISS_COST, check_copy_atoms, check_normalize, holds
from tamp.llm.planners.parsing import DONE, Rejection
from tamp.llm.planners.pruning import Pruner, check_prune
from tamp.llm.planners.state import Node


def _propose(run: Run, node: Node, top_k: int, proposal: str, normalize: str, temperature: float, goals_text):
    """(step, S_llm) pairs for ``node``, best first; ``done`` is never proposed (goals terminate).

    ``proposal="score"`` ranks every applicable skill (the search verifies the first
    ``top_k``, and further ones only while none of those is feasible); ``"generate"``
    gives at most ``top_k``.
    """
    applicable = run.symbolic.applicable(node.symbolic)
    if not applicable:
        return []
    if proposal == "generate":
        executed = run.executed_text(node)
        prompt = prompts.build(run.session.fewshot, "plan", run.objects, run.relations_text(node), run.problem.instruction or "",
                               goals=goals_text, executed=executed)  # fmt: skip
        # the model continues the plan; its next (up to) k actions are the proposals
        gen = run.llm.generate(prompt, max_tokens=24 * top_k + 16, stop=["\n"], temperature=temperature, seed=run.seed)
        if gen is None:
            return []
        text = gen.text.lstrip(", ")
        parsed = run.vocab.parse_skill_list("[" + text, allow_done=True)
        for r in parsed.rejections:
            run.llm.reject(r, f"step {len(node.steps) + 1}: proposal")
        out, seen = [], set()
        for step in parsed.items:
            if step.skill == DONE or step in seen:
                continue
            nxt = run.symbolic.apply(node.symbolic, step)
            if isinstance(nxt, Rejection):
                run.llm.reject(nxt, f"step {len(node.steps) + 1}: proposal")
                continue
            seen.add(step)
            out.append(step)
        return [(s, 1.0 / (rank + 1)) for rank, s in enumerate(out[:top_k])]
    executed = run.executed_text(node)
    texts = prompts.next_options(executed, [run.vocab.surface(s.skill, s.args) for s in applicable], done=False)
    values = run.option_values("plan", node, texts, normalize, goals=goals_text, executed=executed)
    if not any(math.isfinite(v) for v in values):
        return []
    p = softmax(values)
    order = sorted(range(len(applicable)), key=lambda i: -p[i])
    return [(applicable[i], p[i]) for i in order]


def _learned_geo(run: Run, node: Node, proposals: list, feasibility: Callable) -> list:
    """The proposals with S_geo > 0 by the learned model, best S_llm x S_geo first."""
    scored = [(step, s_llm * learned_score(run, feasibility, node, step)) for step, s_llm in proposals]
    scored = [item for item in scored if item[1] > 0]
    scored.sort(key=lambda item: -item[1])
    return scored


def _expand(run: Run, node: Node, ranked: list, setup: "Setup", beam: int, depth: int) -> list:
    """The verified children of ``node``: its top-k proposals (S_geo = 1 when verified, 0 when
    not), and the rest of the ranking, in order, only while none of those is feasible; then,
    while still none is, those the pruner defers (module docstring, item 6). Proposals the
    pruner prunes are never verified."""
    children: list[Node] = []
    top_k, feasibility = setup.top_k, setup.feasibility
    ranked, deferred = setup.pruner.sort(node, ranked, depth)
    for tier in (ranked[:top_k], ranked[top_k:], deferred):
        if children or run.out_of_time():
            break
        if feasibility is not None:
            tier = _learned_geo(run, node, tier, feasibility)
        for step, s_llm in tier:
            if (feasibility is not None and len(children) >= beam) or run.out_of_time():
                break  # learned S_geo: exact checks only until the node has its best `beam` children
            child = run.extend(node, step, backtrack=True)
            if isinstance(child, Rejection):
                run.llm.reject(child, f"step {depth + 1}: geometry")
                continue
            child.score = node.score + math.log(max(s_llm, 1e-12))
            children.append(child)
    return children


@dataclass
class Searched:
    """How one beam search ended: ``node`` where the first predicted set holds (None when
    none was reached), else ``fallback``, the node holding the most posterior mass, and
    ``best``, the best-scored node of the last depth."""

    node: Node | None
    fallback: Node
    fallback_mass: float
    best: Node
    why: str = ""


@dataclass
class Setup:
    """What every search of one run shares: the predicted sets and how a node proposes."""

    goals: list[frozenset]
    posterior: list[float]
    avoid: frozenset  # atoms no predicted set may hold (written after "not" in the instruction)
    root_mass: float  # the posterior mass of the sets that hold at the root
    max_steps: int
    top_k: int
    proposal: str
    normalize: str
    temperature: float
    feasibility: Callable | None
    shown_goals: list | None  # the predicted sets the next-skill prompts show
    pruner: Pruner


def _search(run: Run, root: Node, setup: Setup, beam: int) -> Searched:
    """The integrated search (module docstring, items 2 and 4) with ``beam`` nodes per depth."""
    goals, posterior, avoid = setup.goals, setup.posterior, setup.avoid
    frontier = [root]
    fallback, fallback_mass = root, setup.root_mass
    why = f"step limit of {setup.max_steps} reached"
    for depth in range(setup.max_steps):
        if run.out_of_time():
            why = f"{run.deadline.describe()} reached"
            break
        children: list[Node] = []
        for node in frontier:
            if run.out_of_time():
                break
            ranked = _propose(run, node, setup.top_k, setup.proposal, setup.normalize, setup.temperature,
                              setup.shown_goals)  # fmt: skip
            children += _expand(run, node, ranked, setup, beam, depth)
        if not children:
            why = f"no feasible proposal at step {depth + 1}"
            break
        children.sort(key=lambda n: -n.score)
        for child in children:  # the best-scored child where the first predicted goal set holds ends the search
            atoms = set(child.relations(run.problem, run.symbolic))  # the classifiers run once per child
            if holds(goals[0], avoid, atoms):
                return Searched(child, fallback, fallback_mass, child)
            mass = held_mass(atoms, goals, posterior, avoid)
            if mass > fallback_mass:
                fallback, fallback_mass = child, mass
        frontier = children[:beam]
    return Searched(None, fallback, fallback_mass, frontier[0] if frontier else root, why)


def _shoot(run: Run, goal: frozenset, avoid: frozenset, width: int, max_steps: int, normalize: str,
           extra: dict) -> Plan | None:  # fmt: skip
    """Shooting (Text2Motion's hybrid planner, first stage): ``width`` whole plans decoded
    by the LLM (:func:`tamp.llm.planners.hierarchical.decode_plans`), best first; the first that
    verifies geometrically and ends where ``goal`` (the first predicted set) holds, by the
    classifiers, is the answer (finished, ``ended_at: shooting``). None when none does."""
    from tamp.llm.planners.hierarchical import decode_plans

    for _, steps in decode_plans(run, width, max_steps, normalize):
        if not steps or run.out_of_time():
            continue
        node = run.root()
        for step in steps:
            node = run.extend(node, step, backtrack=True)
            if isinstance(node, Rejection):
                run.llm.reject(node, "shooting")
                break
        else:
            if holds(goal, avoid, set(node.relations(run.problem, run.symbolic))):
                extra["ended_at"] = "shooting"
                return run.finish(node.steps, "", extra)
    return None


SHOOTING = ("none", "first", "fallback", "auto")


def search_depth(goal: frozenset, distance: int | None, given: int | None = None) -> int:
    """The search's depth: :func:`~tamp.llm.planners.belief.step_budget` with a floor of 10 or two
    steps per atom of ``goal`` plus 4 (a pick and a place per atom, slack for the hook)."""
    return step_budget(distance, given, max(10, 2 * len(goal) + 4))


def _goal_sets(run: Run, given, options: dict) -> tuple[GoalBelief, str]:
    """(the goal belief, how it was found): the sets ``given`` by the caller, each with equal
    mass, else predicted (:func:`tamp.llm.planners.belief.goal_belief` with ``options``)."""
    if given is not None:
        goals = _given_goals(run, given)
        return GoalBelief(goals, frozenset(), [1.0 / max(1, len(goals))] * len(goals), "given"), "given"
    return goal_belief(run, **options), "structured"


def _check_options(shooting: str, proposal: str, copy_atoms, prune: str, normalize: str) -> None:
    if shooting not in SHOOTING:
        raise TampError(f"text2motion shooting must be one of {', '.join(SHOOTING)}, not {shooting!r}")
    if proposal not in ("score", "generate"):
        raise TampError(f"text2motion proposal must be 'score' or 'generate', not {proposal!r}")
    check_copy_atoms(copy_atoms)
    check_prune(prune, "text2motion")
    check_normalize(normalize)


def _given_goals(run: Run, goals: str | list) -> list[frozenset]:
    """The caller's goal sets, parsed and checked as the LLM's would be (rejections recorded)."""
    parsed = run.vocab.parse_goal_sets(goals if isinstance(goals, str) else repr([list(g) for g in goals]))
    for r in parsed.rejections:
        run.llm.reject(r, "given goals")
    return parsed.items


@register_planner("text2motion")
def text2motion(
    problem: Problem,
    backend: str | LanguageModel = "local",
    seed: int | None = None,
    time_limit: Deadline | float | None = 120.0,
    max_steps: int | None = None,
    top_k: int = 3,
    beam: int = 1,
    proposal: str = "score",
    normalize: str = "sum",
    temperature: float = 0.0,
    goal_beam: int = 2,
    goals: str | list | None = None,
    feasibility: Callable | None = None,
    examples=None,
    adapter: str | bool | None = None,
    shooting: str = "auto",
    miss_cost: float = MISS_COST,
    copy_atoms: bool = True,
    retry_beam: int | None = None,
    prune: str = "budget",
    lexical: float = LEXICAL_WEIGHT,
    goal_normalize: str = GOAL_NORMALIZE,
) -> Plan:
    """Text2Motion's hybrid planner: shooting, then the integrated search (module docstring).

    ``goals``: goal predicate sets given by the caller instead of predicted (text in the
    LLM's format, ``"[['on(red, rack)']]"``, or lists of such atom strings); parsed and
    checked the same way. ``proposal``: ``"score"`` or ``"generate"`` (module docstring).
    ``max_steps``: the search depth; by default :func:`search_depth` of the first predicted set.
    ``shooting``: ``"first"``, ``"fallback"``, ``"none"``, or ``"auto"``: ``"first"`` under the
    domain's own adapter trained on its templates, else ``"none"`` (module docstring, item 3).
    ``miss_cost``: what a predicted set pays per named object it leaves out
    (:func:`tamp.llm.planners.decoding.decode_goal_sets`). ``copy_atoms``: the atoms the
    instruction writes out, the counts it puts on a type and the objects it lists are
    constraints on the predicted sets (:func:`tamp.llm.planners.instruction.read_constraints`).
    ``retry_beam``: when the search ends without reaching the first predicted set, it runs
    once more from the root with this beam (iterative broadening; module docstring, item 5);
    ``None``: no second search.
    ``prune``: ``"budget"`` (the default), ``"dead-ends"`` or ``"none"``: which proposals the
    search skips without verifying them, and which it verifies last (module docstring, item 6).
    ``feasibility``: a learned S_geo, ``fn(problem, scene, step) -> [0, 1]`` (e.g.
    :func:`tamp.learned.feasibility.affordance`): proposals are ranked by S_llm x S_geo from the model and
    verified exactly in that order until the node has ``beam`` feasible children (for the
    successor scenes and the returned plan), instead of running the motion planners for
    every proposal.
    ``lexical``, ``goal_normalize``: the lexical prior's weight and the option scores of goal
    decoding (:func:`tamp.llm.planners.decoding.predict_goal_sets`; ``normalize`` is the proposals').
    """
    _check_options(shooting, proposal, copy_atoms, prune, normalize)
    check_normalize(goal_normalize, GOAL_NORMALIZATIONS)
    run = Run(problem, "text2motion", backend, seed, time_limit, examples, adapter=adapter)
    if shooting == "auto":
        shooting = "first" if run.session.own_templates else "none"
    top_k, beam = max(1, int(top_k)), max(1, int(beam))
    belief, decoding = _goal_sets(run, goals, dict(
        normalize=goal_normalize, beam=goal_beam, top=top_k, miss_cost=miss_cost, copy_atoms=copy_atoms, lexical=lexical))
    goals, avoid, posterior = belief.sets, belief.forbidden, belief.posterior
    extra = _recorded(run, belief, decoding, normalize=normalize, lexical=lexical, proposal=proposal, top_k=top_k,
                      beam=beam, s_geo="verified" if feasibility is None else "learned")  # fmt: skip
    if not goals:
        return run.finish([], "no valid goal predicate set was predicted", extra)
    root = run.root()
    atoms = set(root.relations(run.problem, run.symbolic))
    if holds(goals[0], avoid, atoms):
        return run.finish([], "", extra)
    pruner = Pruner(run.symbolic, run.state_space, goals[0], prune, 0, avoid)
    max_steps = pruner.max_steps = search_depth(goals[0], pruner.distance(pruner.symbolic.init), max_steps)
    extra.update(shooting=shooting, prune=prune, max_steps=max_steps)
    if shooting == "first" and (shot := _shoot(run, goals[0], avoid, top_k, max_steps, normalize, extra)) is not None:
        return shot
    shown_goals = extra["predicted_goals"]
    if run.session.adapted:  # an adapter learned next skills given one goal set, or from the instruction alone
        shown_goals = shown_goals[:1] if run.session.shows_goals else None
    setup = Setup(goals, posterior, avoid, held_mass(atoms, goals, posterior, avoid), max_steps, top_k, proposal,
                  normalize, temperature, feasibility, shown_goals, pruner)  # fmt: skip
    return _search_and_finish(run, root, setup, beam, retry_beam, shooting, extra)


def _recorded(run: Run, belief: GoalBelief, decoding: dict, **options) -> dict:
    """What the plan's JSON records of a run: the goal decoding, the predicted sets (and the
    atoms they keep false) and the options."""
    extra = {"goal_decoding": decoding, "goal_normalize": belief.normalize, **options,
             "predicted_goals": [sorted(run.vocab.atom_surface(a) for a in g) for g in belief.sets]}  # fmt: skip
    if belief.forbidden:
        extra["forbidden"] = sorted(run.vocab.atom_surface(a) for a in belief.forbidden)
    return extra


def _search_and_finish(run: Run, root: Node, setup: Setup, beam: int, retry_beam: int | None, shooting: str,
                       extra: dict) -> Plan:  # fmt: skip
    """The integrated search (with one broadened retry), then shooting as a fallback, then
    the plan of most posterior mass (module docstring, items 3-5)."""
    goals, avoid = setup.goals, setup.avoid
    found = _search(run, root, setup, beam)
    if found.node is None and retry_beam is not None and retry_beam > beam and not run.out_of_time():
        # iterative broadening (Ginsberg & Harvey 1992): the greedy search missed the first set
        retry = _search(run, root, setup, retry_beam)
        extra["retry_beam"] = retry_beam
        if retry.node is not None or retry.fallback_mass > found.fallback_mass:
            found = retry
    extra["pruned"] = dict(setup.pruner.counts)
    if found.node is not None:
        if "retry_beam" in extra:
            extra["ended_at"] = "retry"
        return run.finish(found.node.steps, "", extra)
    why = found.why
    if shooting == "fallback" and not run.out_of_time():
        if (shot := _shoot(run, goals[0], avoid, setup.top_k, setup.max_steps, setup.normalize, extra)) is not None:
            return shot
    if found.fallback_mass > 0:
        extra["ended_at"] = "most posterior mass"
        return run.finish(found.fallback.steps, why, extra)
    return run.finish(found.best.steps, why, extra)
