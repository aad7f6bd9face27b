"""Structured decoding: goal sets chosen only from the domain's grounded vocabulary.

Instead of free generation (whose output must be parsed and may name unknown objects,
wrong arities or types), a goal set is decoded one atom at a time: at each position the
backend scores every grounded atom not chosen yet, plus closing the set, as the
continuation of the prompt, in one batched pass for all the beam's hypotheses
(``score_many``). Only well-formed atoms can be
chosen, so goal prediction can never be rejected for syntax, arity, objects or types.

The search is a small beam over partial sets (``beam`` hypotheses, each extended by its
best options); finished sets are ranked by their total score and returned best first, so
the caller gets several alternative goal sets, as Text2Motion's goal prediction does.

The sets are then ordered by *expected success* (minimum-Bayes-risk choice): with the
decoded sets as the hypotheses about the goal (posterior ``softmax(scores)``), reaching a
set S also reaches every hypothesis H contained in S, but each atom of S that H does not
ask for is a risk: it may undo what the instruction wanted kept, or be hard to reach. So S
succeeds with probability ``sum(p(H) * (1 - SUPERSET_RISK) ** len(S - H) for H <= S)``.
A likely set that misses one atom of a larger set comes after it when the larger set has
at least ``SUPERSET_RISK`` times its mass (planning to the larger set satisfies both
readings; when it cannot be planned, the planners move on to the next), and stays first
when the larger set is a long shot. Sets that already hold in the initial state come
last (:func:`changes_first`).

Why the risk (measured 2026-12-21, TableEnv suite, docs/llm.md *Distilled model*): with none
(``SUPERSET_RISK = 0``), any decoded superset outranks the set it contains, however
unlikely. An adapter trained on the "put X on the rack, then pick up Y" families decodes
"Pick up the red box." as {inhand(red)} with 99% of the mass and {inhand(red), on(blue,
rack), on(green, rack)} with 1%, and the 1% set came first (expected success 0.9995 vs
0.986): text2motion's greedy search never reached it and lost four of nine single-step rows.
0.5, the one value tried, gave text2motion 46 of 63 rows instead of 41 with that adapter.

Option scores (``normalize``):

- ``sum``: the option's summed token log-probability;
- ``mean``: its per-token mean (length-normalised);
- ``pmi``: ``log p(option | prompt) - log p(option | content-free prompt)``, the pointwise
  mutual information between option and instruction (Holtzman et al. 2021, surface-form
  competition): the content-free prompt is the same prompt with the instruction left
  empty, so what an option gains is what the instruction adds.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field, replace
from typing import Callable

from tamp.deadline import Deadline
from tamp.llm.planners.grounding import LEXICAL_WEIGHT, Grounding
from tamp.llm.planners.instruction import Constraints, mentions_enough, named_subjects, read_constraints
from tamp.llm.planners.parsing import GroundAtom, arguments, is_negative, negative, positive, split_literals

NORMALIZATIONS = ("mean", "sum", "pmi")
SUPERSET_RISK = 0.5  # the chance that an atom the goal did not ask for breaks it (see the module doc)
# nats per object the instruction names that a finished set leaves out (named_subjects); 2.0 was
# best on held-out template data but lost text2motion 3 suite rows (docs/experiments.md, 2026-12-23): off
MISS_COST = 0.0
COVER_COST = 3.0  # nats a goal set pays per request of the instruction it leaves unmet
# Under PMI a set holds at most this many atoms more than the instruction makes requests, and
# at least DEPTH_FLOOR: each atom is one more pass of the model over every open option, and
# PMI scores, unlike summed ones, give no bound to stop at (347 suite rows, 2026-12-25: 2
# have a gold goal larger than that).
REQUEST_SLACK = 2
DEPTH_FLOOR = 3
# The share of a run's remaining time the decoder may use before it stops adding atoms (once
# some set is closed): planning the sets needs the rest.
DECODE_SHARE = 0.6
# After the first atom, a hypothesis is extended only by the literals that scored among its
# parent's best SHORTLIST (and the written-out ones, and the best two meeting each request of
# the instruction, so every request can still be met): each pass of the model costs about as
# much as the option tokens it scores, and an atom far down one position's ranking rarely
# tops the next (see docs/llm-new-domains.md, eighth session). 0 scores every literal.
SHORTLIST = 16
# Goal sets: ``auto`` decodes under PMI unless the model's adapter was trained on this domain's
# hand-written templates (``sum``). A model on a domain it never saw copies the listed
# relations ("Launder the black dress." decoded as in-hamper(black-dress), which the prompt
# lists, 8 nats above laundered(black-dress)); the content-free prompt lists them too, so PMI
# keeps what the instruction adds. Dev set of benchmarks/llm_new_domains.py, llmp, general adapter: sum
# 44/107, pmi 69/107. With TableEnv's own adapter PMI decodes sets that cannot be planned
# (task 2 seed 8: 120 s, unsolved; sum: 7.5 s, solved), and ``sum`` may stop decoding early.
# An adapter ``tamp train-llm`` made from sampled goals (4 minutes from the general one) still
# copies the list: held-out 7 (read since), llmp under sum 17/60, under pmi 39/60, general 30/60.
GOAL_NORMALIZE = "auto"
GOAL_NORMALIZATIONS = (*NORMALIZATIONS, "auto")


def check_normalize(normalize: str, allowed: tuple[str, ...] = NORMALIZATIONS) -> str:
    from tamp.errors import TampError

    if normalize not in allowed:
        raise TampError(f"normalize must be one of {', '.join(allowed)}, not {normalize!r}")
    return normalize


def resolve_normalize(normalize: str, own_templates: bool) -> str:
    """``normalize`` with ``auto`` resolved: ``sum`` under the domain's own adapter trained on
    its hand-written templates, else ``pmi`` (see :data:`GOAL_NORMALIZE`)."""
    return ("sum" if own_templates else "pmi") if normalize == "auto" else normalize


def check_copy_atoms(copy_atoms) -> bool:
    from tamp.errors import TampError

    if not isinstance(copy_atoms, bool):
        raise TampError(f"copy_atoms must be True or False, not {copy_atoms!r}")
    return copy_atoms


def option_values(account, prompt: str, options: list[str], normalize: str, null_prompt: str | None = None) -> list[float]:
    """One value per option (higher is better) under ``normalize``; ``-inf`` where the
    backend gave none. ``pmi`` needs ``null_prompt``: the content-free variant of ``prompt``."""
    return option_values_many(account, [(prompt, options, null_prompt)], normalize)[0]


def option_values_many(account, requests: list[tuple[str, list[str], str | None]], normalize: str) -> list[list[float]]:
    """:func:`option_values` for several ``(prompt, options, null_prompt)`` requests, scored
    together (``account.score_many``: one pass on the local backend)."""
    if not requests:
        return []
    results = account.score_many([(prompt, options) for prompt, options, _ in requests])
    key = "mean_logprob" if normalize == "mean" else "logprob"
    out = [[-math.inf] * len(options) if result is None else _by_option(result, options, key)
           for (_, options, _), result in zip(requests, results)]  # fmt: skip
    if normalize != "pmi":
        return out
    nulls = [i for i, (_, _, null) in enumerate(requests) if null is not None and results[i] is not None]
    bases = account.score_many([(requests[i][2], requests[i][1]) for i in nulls]) if nulls else []
    for i, base in zip(nulls, bases):
        if base is not None:
            out[i] = [v - b if math.isfinite(v) and math.isfinite(b) else v
                      for v, b in zip(out[i], _by_option(base, requests[i][1], "logprob"))]  # fmt: skip
    return out


def _by_option(result, options: list[str], key: str) -> list[float]:
    by_text = {}
    for s in result.scores:
        by_text.setdefault(s.option, s)
    out = []
    for i, opt in enumerate(options):
        s = by_text.get(opt) or (result.scores[i] if i < len(result.scores) else None)
        v = None if s is None else getattr(s, key)
        out.append(float(v) if v is not None and math.isfinite(float(v)) else -math.inf)
    return out


@dataclass(order=True)
class _Hypothesis:
    score: float
    atoms: tuple[GroundAtom, ...] = field(compare=False)
    shortlist: frozenset | None = field(default=None, compare=False)  # literals that may join next; None: any


def _complement(literal: GroundAtom) -> GroundAtom:
    return positive(literal) if is_negative(literal) else negative(literal)


def _quoted(atom_text: str) -> str:
    return repr(atom_text)


@dataclass
class GoalDecoding:
    """The decoded goal sets, best first, with what the decoder did."""

    sets: list[frozenset]
    scores: list[float]
    calls: int
    values: list[float] = field(default_factory=list)  # expected success of each set (see the module doc)
    forbidden: frozenset = frozenset()  # atoms no set may hold, in the goal too: those written after "not"
    normalize: str = "sum"  # how the options were scored


def by_expected_success(sets: list[frozenset], scores: list[float],
                        risk: float = SUPERSET_RISK) -> tuple[list[int], list[float]]:  # fmt: skip
    """Indices of ``sets`` ordered by expected success (ties: by score), and each set's
    expected success: the posterior mass ``softmax(scores)`` of the sets it contains, each
    discounted by ``(1 - risk)`` per atom it lacks (see the module doc)."""
    if not sets:
        return [], []
    top = max(scores)
    weights = [math.exp(v - top) if math.isfinite(v) else 0.0 for v in scores]
    total = sum(weights) or 1.0
    p = [w / total for w in weights]
    values = [sum(p[j] * (1.0 - risk) ** len(s - h) for j, h in enumerate(sets) if h <= s) for s in sets]
    order = sorted(range(len(sets)), key=lambda i: (-round(values[i], 12), -scores[i]))
    return order, values


def decode_goal_sets(account, prompt: str, null_prompt: str | None, vocabulary: list[GroundAtom], surface,
                     normalize: str = "sum", beam: int = 2, max_atoms: int = 6, top: int = 3,
                     consistent: Callable[[tuple], bool] | None = None,
                     named: frozenset = frozenset(), miss_cost: float = 0.0,
                     required: frozenset = frozenset(), forbidden: frozenset = frozenset(),
                     at_least: tuple = (), prior: dict | None = None,
                     demands: list[frozenset] = (), cover_cost: float = 0.0,
                     joinable: Callable[[tuple], Callable] | None = None,
                     deadline: Deadline | None = None, shortlist: int = SHORTLIST) -> GoalDecoding:  # fmt: skip
    """Goal sets over ``vocabulary`` (ground atoms; ``surface(atom)`` is how the prompt writes
    one), decoded after ``prompt``, which ends where the goal list opens (``...: [``).
    ``consistent(atoms)``: whether a set of atoms can hold together (options that would make
    the set impossible are never offered).

    Every option is an atom with what follows it: ``'on(red, rack)',`` (more atoms follow)
    or ``'on(red, rack)']]`` (the set and the list end). The tokenizer merges a closing quote
    with the punctuation after it, so an option that stopped at the quote would end in a
    token the model never sees there; after the comma, the space of the next atom always
    starts a new token, so option boundaries are token boundaries of the whole answer.

    ``named``, ``miss_cost``: closing a set costs ``miss_cost`` per object of ``named`` that
    none of its atoms mentions (see :func:`~tamp.llm.planners.instruction.named_subjects`).
    ``required``, ``forbidden``: lexical constraints (Hokamp & Liu 2017), the atoms the
    instruction writes out (:func:`~tamp.llm.planners.instruction.written_atoms`): a set closes
    only once it holds every required atom, and never holds a forbidden one; the forbidden
    atoms are part of the goal (``GoalDecoding.forbidden``: the planners keep them false). Required atoms outside the
    vocabulary, or that no reachable state holds together, are dropped, so they never leave
    the decoder without a set.

    ``at_least``: (objects, n) pairs (:func:`~tamp.llm.planners.instruction.counted_objects`,
    one per listed object): a set closes only once its atoms mention at least n of the
    objects; when no set can, the counts are dropped. ``prior``: literal -> what choosing it
    adds to a set's score (:mod:`tamp.llm.planners.grounding`). ``demands``: per request of the
    instruction, the literals that meet it (:meth:`~tamp.llm.planners.grounding.Grounding.demands`);
    closing a set costs ``cover_cost`` per request none of its atoms meets. ``joinable(atoms)``:
    which literals can join ``atoms`` (a predicate), the same as ``consistent`` per literal
    but in one pass. ``deadline``: once it has passed and some set is closed, no atom is added.
    ``shortlist``: after the first atom, only the literals among the parent hypothesis's best
    ``shortlist`` options (and the required ones) are offered (0: every literal)."""
    vocabulary = [a for a in vocabulary if a not in forbidden]
    required = required & frozenset(vocabulary)
    if consistent is not None and required and not consistent(tuple(required)):
        required = frozenset()
    max_atoms = max(max_atoms, len(required), *(n for _, n in at_least))  # room for what is written out and counted
    texts = {a: _quoted(surface(a)) for a in vocabulary}
    live = [_Hypothesis(0.0, ())]
    finished: list[_Hypothesis] = []
    calls = 0
    for depth in range(max_atoms):
        if finished and deadline is not None and deadline.expired():
            break
        grown: list[_Hypothesis] = []
        offered = lambda h: _extensions(h.atoms, vocabulary, consistent, required, joinable, h.shortlist)  # noqa: E731
        asked = _requests(live, prompt, null_prompt, texts, depth + 1 < max_atoms, offered)
        answers = option_values_many(account, [request for _, _, request in asked], normalize) if asked else []
        for (hyp, rest, (_, options, _)), values in zip(asked, answers):
            _close_only_when_said(values, hyp.atoms, rest, named, miss_cost, required, at_least, prior)
            _cost_unmet(values, hyp.atoms, rest, demands, cover_cost)
            calls += 1
            best = _best_literals(values, rest, shortlist, demands) if shortlist else None
            for i in _chosen(values, hyp.atoms, rest, beam, demands if cover_cost else ()):
                if not math.isfinite(values[i]):
                    continue
                atoms = (*hyp.atoms, rest[i % len(rest)])
                (finished if i < len(rest) else grown).append(_Hypothesis(hyp.score + values[i], atoms, best))
        live = _best_distinct(grown, beam)
        if not live:
            break
        done = sorted((h.score for h in finished), reverse=True)
        if normalize == "sum" and len(done) >= top and live[0].score <= done[top - 1]:
            break  # summed log-probabilities only fall: no open set can enter the best `top`
    if at_least and not finished:  # no set mentions that many: the count was misread
        again = decode_goal_sets(account, prompt, null_prompt, vocabulary, surface, normalize, beam, max_atoms, top,
                                 consistent, named, miss_cost, required, forbidden, prior=prior,
                                 demands=demands, cover_cost=cover_cost, joinable=joinable,
                                 deadline=deadline, shortlist=shortlist)  # fmt: skip
        return replace(again, calls=again.calls + calls)
    return _ranked(finished, top, calls, forbidden)


def _best_distinct(grown: list[_Hypothesis], beam: int) -> list[_Hypothesis]:
    """The best ``beam`` partial sets; identical sets reached in another order are one hypothesis."""
    unique: dict[frozenset, _Hypothesis] = {}
    for h in sorted(grown, reverse=True):
        unique.setdefault(frozenset(h.atoms), h)
    return list(unique.values())[: max(1, beam)]


def _chosen(values: list[float], atoms: tuple, rest: list, beam: int, demands=()) -> list[int]:
    """The options a hypothesis grows by: its best ``beam``, and, when all of them close a set
    that leaves a request of ``demands`` unmet, its best option that goes on with a literal
    meeting one (else any): a set stopped short of a request is weighed against one that
    meets it ("print it onto all three sheets")."""
    n = len(rest)
    chosen = sorted(range(len(values)), key=lambda j: -values[j])[: max(1, beam)]
    if not demands or len(values) == n or any(i >= n for i in chosen) or not math.isfinite(values[chosen[0]]):
        return chosen
    unmet = [d for d in demands if not d.intersection((*atoms, rest[chosen[0]]))]
    if unmet:
        going = [j for j in range(n, len(values)) if math.isfinite(values[j])]
        meeting = [j for j in going if any(rest[j - n] in d for d in unmet)]
        if meeting or going:
            chosen.append(max(meeting or going, key=lambda j: values[j]))
    return chosen


def _requests(live: list[_Hypothesis], prompt: str, null_prompt: str | None, texts: dict, more: bool,
              extensions: Callable[[tuple], list]) -> list:  # fmt: skip
    """Per open hypothesis with literals left to add: (the hypothesis, those literals, its
    scoring request): each literal closing the set, and (``more``: room for another atom)
    each leaving it open. The whole beam is scored in one pass."""
    asked = []
    for hyp in live:
        rest = extensions(hyp)
        if rest:
            written = "[" + " ".join(texts[a] + "," for a in hyp.atoms)
            sep = " " if hyp.atoms else ""
            options = [sep + texts[a] + "]]" for a in rest]
            options += [sep + texts[a] + "," for a in rest] if more else []
            asked.append((hyp, rest, (prompt + written, options, None if null_prompt is None else null_prompt + written)))
    return asked


def _ranked(finished: list[_Hypothesis], top: int, calls: int, forbidden: frozenset) -> GoalDecoding:
    """The best ``top`` distinct closed sets, ordered by expected success."""
    out: dict[frozenset, float] = {}
    for h in sorted(finished, reverse=True):
        out.setdefault(frozenset(h.atoms), h.score)
    sets = list(out)[:top]
    order, values = by_expected_success(sets, [out[s] for s in sets])
    return GoalDecoding([sets[i] for i in order], [out[sets[i]] for i in order], calls, [values[i] for i in order],
                        forbidden)  # fmt: skip


def _best_literals(values: list[float], rest: list, keep: int, demands=()) -> frozenset:
    """The ``keep`` literals of ``rest`` with the best value over their options (closing the
    set or not: ``values`` holds ``len(rest)`` of each, closing first), and the best two that
    meet each of ``demands``, so that every request can still be met."""
    n = len(rest)
    best: dict = {}
    for j, v in enumerate(values):
        if math.isfinite(v) and v > best.get(rest[j % n], -math.inf):
            best[rest[j % n]] = v
    ranked = sorted(best, key=lambda a: -best[a])
    kept = set(ranked[:keep])
    for demand in demands:
        kept.update([a for a in ranked if a in demand][:2])
    return frozenset(kept)


def _extensions(atoms: tuple, vocabulary: list, consistent, required: frozenset, joinable=None,
                shortlist: frozenset | None = None) -> list:  # fmt: skip
    """The literals of ``vocabulary`` that may join the set ``atoms``: not in it, not its
    complement's negation, in ``shortlist`` (or required) when one is given, and
    (``consistent``, or ``joinable`` in one pass) leaving room for the ``required`` ones."""
    chosen = set(atoms)
    rest = [a for a in vocabulary if a not in chosen and _complement(a) not in chosen
            and (shortlist is None or a in shortlist or a in required)]  # fmt: skip
    needed = tuple(required - chosen)  # with the written-out atoms still to come: the set must be able to take them
    if joinable is not None:
        fits = joinable((*atoms, *needed))
        return [a for a in rest if fits(a)]
    if consistent is not None:
        rest = [a for a in rest if consistent((*atoms, a, *needed))]
    return rest


def _close_only_when_said(values: list[float], atoms: tuple, rest: list, named: frozenset, miss_cost: float,
                          required: frozenset, at_least: tuple, prior: dict | None = None) -> None:  # fmt: skip
    """Adjust, in place, the values of closing the set ``atoms`` with each of ``rest`` (the
    first ``len(rest)`` options): ``miss_cost`` per named object left out; never before the
    set holds every ``required`` atom and mentions as many objects as ``at_least`` counts.
    Every option (closing or not) gains its atom's ``prior``."""
    n = len(rest)
    if prior:
        values[:] = [v + prior.get(rest[i % n], 0.0) for i, v in enumerate(values)]
    if miss_cost and named:
        covered = {o for a in atoms for o in arguments(a)}
        values[:n] = [v - miss_cost * len(named - covered - set(arguments(a))) for v, a in zip(values, rest)]
    if required:  # a set may close only once every written-out atom is in it
        missing = required - set(atoms)
        values[:n] = [v if missing <= {a} else -math.inf for v, a in zip(values, rest)]
    if at_least:  # nor before it mentions as many objects as the instruction counts
        values[:n] = [v if mentions_enough((*atoms, a), at_least) else -math.inf for v, a in zip(values, rest)]


def _cost_unmet(values: list[float], atoms: tuple, rest: list, demands, cover_cost: float) -> None:
    """Lower, in place, the value of closing ``atoms`` with each of ``rest`` (the first
    ``len(rest)`` options) by ``cover_cost`` per demand that the closed set does not meet."""
    if not cover_cost or not demands:
        return
    open_ = [d for d in demands if not d.intersection(atoms)]
    for i, a in enumerate(rest):
        values[i] -= cover_cost * sum(1 for d in open_ if a not in d)


def predict_goal_sets(run, normalize: str = "sum", beam: int = 2, top: int = 3, max_atoms: int = 6,
                      miss_cost: float = MISS_COST, copy_atoms: bool = True,
                      lexical: float = LEXICAL_WEIGHT, cover: float = COVER_COST) -> GoalDecoding:  # fmt: skip
    """Goal sets for ``run``'s instruction, structured-decoded over its ground task's facts.

    Only sets that some reachable state satisfies are decoded (when the state space is
    small enough to enumerate, see :mod:`tamp.search.statespace`). ``copy_atoms``: what the
    instruction says outright (atoms written out, counts, listed objects:
    :func:`tamp.llm.planners.instruction.read_constraints`) constrains the sets. The formal goal is
    never read. ``lexical``: the weight of the lexical grounding prior
    (:class:`tamp.llm.planners.grounding.Grounding`; 0 turns it off). ``cover``: what closing a
    set costs per request of the instruction it leaves unmet (nats; 0 turns it off)."""
    task = run.symbolic.task
    root = run.root()
    normalize = resolve_normalize(normalize, run.session.own_templates)
    prompt, null = run.prompt_pair("goals", root, normalize)
    space = run.state_space
    consistent = joinable = None
    if space is not None:
        index = task.fact_index
        consistent = lambda atoms: bool(space.holding(*_indices(atoms, index)).any())  # noqa: E731
        joinable = lambda atoms: _joinable(space, index, atoms)  # noqa: E731
    named = named_subjects(run.problem.instruction or "", task.facts) if miss_cost else frozenset()
    said = read_constraints(run.problem.instruction or "", run.problem, task.facts) if copy_atoms else Constraints()
    if said.exact and (written := _written_set(said, consistent)) is not None:
        decoded = GoalDecoding([written], [0.0], 0, [1.0], said.forbidden)
        return replace(changes_first(decoded, set(root.relations(run.problem, run.symbolic))), normalize=normalize)
    vocabulary = literals(task)
    grounding = Grounding(run.problem, task, run.problem.instruction or "", lexical) if lexical or cover else None
    prior = grounding.priors(vocabulary) if lexical else None
    demands = grounding.demands(vocabulary) if cover else []
    if cover and normalize == "pmi":  # summed scores stop by their own bound
        max_atoms = min(max_atoms, max(DEPTH_FLOOR, len(demands) + REQUEST_SLACK))
    decoded = decode_goal_sets(run.llm, prompt, null, vocabulary, run.vocab.atom_surface, normalize=normalize,
                               beam=beam, max_atoms=max_atoms, top=top, consistent=consistent, named=named,
                               miss_cost=miss_cost, required=said.required, forbidden=said.forbidden,
                               at_least=said.at_least, prior=prior, demands=demands, cover_cost=cover,
                               joinable=joinable, deadline=run.deadline.child(fraction=DECODE_SHARE))  # fmt: skip
    return replace(changes_first(decoded, set(root.relations(run.problem, run.symbolic))), normalize=normalize)


def _joinable(space, index: dict, atoms: tuple) -> Callable[[GroundAtom], bool]:
    """Whether a literal can join ``atoms`` in some reachable state (:meth:`StateSpace.open_facts`)."""
    some, lacks = space.open_facts(*_indices(atoms, index))
    return lambda a: bool((lacks if is_negative(a) else some) >> index[positive(a)] & 1)


def _written_set(said: Constraints, consistent) -> frozenset | None:
    """The goal set of an instruction that is written-out atoms only (``said.exact``): the
    atoms asked for (those asked against stay ``forbidden``, as in every decoding); None when
    no reachable state holds them together (then the model decodes, under the constraints)."""
    together = (*said.required, *(negative(a) for a in said.forbidden))
    return said.required if consistent is None or consistent(together) else None


def literals(task) -> list[GroundAtom]:
    """What a goal set is decoded from: the task's facts, then the negation of each fact that
    holds initially and some skill can make false ("turn off lamp 2" asks for ``not
    lamp-on(lamp2)``). An instruction asks for changes (:func:`changes_first`), and the
    negation of a fact that is false already asks for none, as in the sampled training data
    (:mod:`tamp.llm.train.sampled`); leaving those out keeps the options few."""
    deleted = sorted({i for op in task.ops for i in op.delete if task.init >> i & 1})
    return [*task.facts, *(negative(task.facts[i]) for i in deleted)]


def _indices(literals, index: dict) -> tuple[list[int], list[int]]:
    """(facts to hold, facts to be false) of ``literals``, as indices into the task's facts."""
    wanted, false = split_literals(literals)
    return [index[a] for a in wanted], [index[a] for a in false]


def changes_first(decoded: GoalDecoding, now: set) -> GoalDecoding:
    """``decoded`` with the sets that already hold in ``now`` (the initial state) after those
    that do not, each group in its order. An instruction asks for a change; a set that holds
    already would end the plan before its first step (in the suite benchmark at 318c929, 7 of
    the 86 failed text2motion and llmp runs returned an empty plan that way). When every set
    holds, the first one still wins: the instruction may ask for what is already so."""
    order = sorted(range(len(decoded.sets)), key=lambda i: holds(decoded.sets[i], decoded.forbidden, now))
    return GoalDecoding([decoded.sets[i] for i in order], [decoded.scores[i] for i in order], decoded.calls,
                        [decoded.values[i] for i in order] if decoded.values else [], decoded.forbidden)  # fmt: skip


def holds(goal_set: frozenset, forbidden: frozenset, atoms) -> bool:
    """Whether a decoded goal holds in ``atoms``: every positive literal of the set, none of
    the atoms its negative literals name, none of ``forbidden``."""
    atoms = atoms if isinstance(atoms, (set, frozenset)) else set(atoms)
    return all((positive(a) not in atoms) if is_negative(a) else (a in atoms) for a in goal_set) and not (
        forbidden & atoms)


def goal_formula(goal_set: frozenset, forbidden: frozenset = frozenset()):
    """A decoded goal set as a PDDL goal: the conjunction of its atoms and of the negations of
    ``forbidden`` (sorted, so the same set is the same formula)."""
    from tamp.model.formulas import And, Atom, Not

    wanted, false = split_literals(goal_set)
    atoms = tuple(Atom(a[0], tuple(a[1:])) for a in sorted(wanted))
    return And(atoms + tuple(Not(Atom(a[0], tuple(a[1:]))) for a in sorted(set(false) | set(forbidden))))


def undominated(sets: list[frozenset]) -> list[frozenset]:
    """``sets`` (best first) without those strictly contained in a better-ranked one."""
    return [s for i, s in enumerate(sets) if not any(s < better for better in sets[:i])]
