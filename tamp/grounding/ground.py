"""Ground a problem: typed bindings pruned by static facts, DNF preconditions, relaxed reachability."""

from __future__ import annotations

import time
from dataclasses import dataclass
from functools import cache
from itertools import product

from tamp.errors import TampError
from tamp.grounding.normalize import TRUE_DNF, GroundingContext, ground_atom, to_dnf
from tamp.grounding.reachability import RelaxedOp, relaxed_reachable
from tamp.grounding.task import (
    CondEffect,
    Conjunction,
    GroundAtom,
    GroundingStats,
    GroundOp,
    GroundTask,
    atom_str,
    mask,
)
from tamp.model import (
    And,
    AndEffect,
    Atom,
    Effect,
    Equals,
    ForallEffect,
    Formula,
    Literal,
    Not,
    Problem,
    Skill,
    When,
)
from tamp.model.formulas import subformulas


@dataclass
class _RawEffect:
    condition: tuple[frozenset[GroundAtom], frozenset[GroundAtom]] | None
    atom: GroundAtom
    negated: bool


@dataclass
class _RawOp:
    skill: str
    args: tuple[str, ...]
    pos: frozenset[GroundAtom]
    neg: frozenset[GroundAtom]
    effects: list[_RawEffect]


def static_predicates(problem: Problem) -> frozenset[str]:
    """Predicates that no skill's effect mentions."""
    changed = set()
    for skill in problem.domain.skills.values():
        for node in subformulas(skill.effect):
            if isinstance(node, Literal):
                changed.add(node.atom.predicate)
    return frozenset(p for p in problem.domain.predicates if p not in changed)


def ground(problem: Problem) -> GroundTask:
    """Ground ``problem`` into a :class:`GroundTask` of reachable facts and operators."""
    start = time.perf_counter()
    statics = static_predicates(problem)
    init_atoms = {(a.predicate, *a.args) for a in problem.init}
    ctx = GroundingContext(
        static_predicates=statics,
        static_true=frozenset(a for a in init_atoms if a[0] in statics),
        objects_of_type=cache(problem.objects_of_type),
    )
    stats = GroundingStats()
    raw_ops: list[_RawOp] = []
    for skill in problem.domain.skills.values():
        raw_ops.extend(_ground_skill(skill, ctx, stats))
    fluent_init = {a for a in init_atoms if a[0] not in statics}
    goal_dnf = to_dnf(problem.goal, {}, ctx, "goal")
    task = _build_task(problem.name, fluent_init, raw_ops, goal_dnf, stats)
    stats.seconds = time.perf_counter() - start
    return task


# ---------------------------------------------------------------------- skills


def _top_level_constraints(formula: Formula, ctx: GroundingContext) -> list[tuple[frozenset[str], Formula]]:
    """Static literals and (in)equalities of the precondition's top-level conjunction."""
    out = []
    stack = [formula]
    while stack:
        node = stack.pop()
        if isinstance(node, And):
            stack.extend(node.parts)
            continue
        core = node.arg if isinstance(node, Not) else node
        if isinstance(core, Atom) and core.predicate in ctx.static_predicates:
            out.append((frozenset(a for a in core.args if a.startswith("?")), node))
        elif isinstance(core, Equals):
            out.append((frozenset(a for a in (core.left, core.right) if a.startswith("?")), node))
    return out


def _bindings(skill: Skill, ctx: GroundingContext, stats: GroundingStats):
    """Parameter bindings in declaration order, pruned as soon as a static constraint is decided."""
    params = skill.parameters
    constraints = _top_level_constraints(skill.precondition, ctx)
    # Check each constraint at the first position where all its variables are bound.
    by_depth: list[list[Formula]] = [[] for _ in params]
    names = [p.name for p in params]
    for variables, node in constraints:
        depth = max((names.index(v) for v in variables), default=0) if params else 0
        if params:
            by_depth[depth].append(node)
    binding: dict[str, str] = {}

    def extend(depth: int):
        if depth == len(params):
            yield dict(binding)
            return
        for obj in ctx.objects_of_type(params[depth].type):
            stats.bindings_tried += 1
            binding[names[depth]] = obj
            if all(to_dnf(node, binding, ctx, skill.name) for node in by_depth[depth]):
                yield from extend(depth + 1)
        binding.pop(names[depth], None)

    yield from extend(0)


def _ground_effect(effect: Effect, binding: dict[str, str], ctx: GroundingContext, where: str, condition=None):
    if isinstance(effect, Literal):
        yield _RawEffect(condition, ground_atom(effect.atom, binding), effect.negated)
    elif isinstance(effect, AndEffect):
        for part in effect.parts:
            yield from _ground_effect(part, binding, ctx, where, condition)
    elif isinstance(effect, ForallEffect):
        domains = [ctx.objects_of_type(v.type) for v in effect.variables]
        for values in product(*domains):
            inner = {**binding, **dict(zip((v.name for v in effect.variables), values))}
            yield from _ground_effect(effect.body, inner, ctx, where, condition)
    elif isinstance(effect, When):
        for pos, neg in to_dnf(effect.condition, binding, ctx, where):
            conj = (pos, neg) if condition is None else (pos | condition[0], neg | condition[1])
            if conj[0] & conj[1]:
                continue
            # An always-true condition is an unconditional effect.
            yield from _ground_effect(effect.body, binding, ctx, where, conj if conj[0] or conj[1] else None)
    else:
        raise TampError(f"{where}: not an effect: {effect!r}")


def _ground_skill(skill: Skill, ctx: GroundingContext, stats: GroundingStats):
    for binding in _bindings(skill, ctx, stats):
        args = tuple(binding[p.name] for p in skill.parameters)
        where = "(" + " ".join((skill.name, *args)) + ")"
        dnf = to_dnf(skill.precondition, binding, ctx, where)
        if not dnf:
            continue
        effects = list(_ground_effect(skill.effect, binding, ctx, where))
        for pos, neg in dnf:
            yield _RawOp(skill.name, args, pos, neg, effects)


# ---------------------------------------------------------------------- task


def _build_task(name: str, init: set[GroundAtom], raw_ops: list[_RawOp], goal_dnf, stats: GroundingStats) -> GroundTask:
    relaxed: list[RelaxedOp] = []
    main: list[int] = []  # index in ``relaxed`` of each op's unconditional part
    for op in raw_ops:
        main.append(len(relaxed))
        relaxed.append(RelaxedOp(op.pos, frozenset(e.atom for e in op.effects if not e.negated and e.condition is None)))
        for e in op.effects:
            if e.condition is not None and not e.negated:
                relaxed.append(RelaxedOp(op.pos | e.condition[0], frozenset([e.atom])))
    reached, fired = relaxed_reachable(init, relaxed)
    live = [op for i, op in enumerate(raw_ops) if fired[main[i]]]

    # Facts true initially that no live skill deletes are constants: drop them from states.
    deleted = {e.atom for op in live for e in op.effects if e.negated}
    constant = {f for f in init if f not in deleted}

    def simplify(pos, neg):
        """Drop constant and never-true literals; None when the conjunction cannot hold."""
        if not pos <= reached or neg & constant:
            return None
        return pos - constant, neg & reached

    facts = sorted(f for f in reached if f not in constant)
    index = {f: i for i, f in enumerate(facts)}

    def conj(pos, neg) -> Conjunction:
        return Conjunction.of(tuple(index[f] for f in pos), tuple(index[f] for f in neg))

    ops: list[GroundOp] = []
    for op in live:
        pre = simplify(op.pos, op.neg)
        if pre is None:
            continue
        add = tuple(sorted({index[e.atom] for e in op.effects if e.condition is None and not e.negated and e.atom in index}))
        delete = tuple(
            sorted({index[e.atom] for e in op.effects if e.condition is None and e.negated and e.atom in index})
        )
        conditional = []
        for cond_key, group in _group_conditions(op.effects).items():
            cond = simplify(*cond_key)
            if cond is None:
                continue
            c_add = tuple(sorted({index[e.atom] for e in group if not e.negated and e.atom in index}))
            c_del = tuple(sorted({index[e.atom] for e in group if e.negated and e.atom in index}))
            if not cond[0] and not cond[1]:
                add, delete = tuple(sorted(set(add) | set(c_add))), tuple(sorted(set(delete) | set(c_del)))
                continue
            conditional.append(CondEffect(conj(*cond), c_add, c_del, mask(c_add), mask(c_del)))
        ops.append(
            GroundOp(op.skill, op.args, conj(*pre), add, delete, tuple(conditional), mask(add), mask(delete))
        )
    goals = []
    for pos, neg in goal_dnf:
        simple = simplify(pos, neg)
        if simple is not None:
            goals.append(conj(*simple))
    unreachable = None if goals else _unreachable_reason(goal_dnf, reached, constant)
    stats.facts, stats.operators = len(facts), len(ops)
    init_mask = mask(tuple(index[f] for f in init if f in index))
    return GroundTask(name, facts, init_mask, ops, list(dict.fromkeys(goals)), stats, unreachable)


def _group_conditions(effects: list[_RawEffect]) -> dict:
    groups: dict = {}
    for e in effects:
        if e.condition is not None:
            groups.setdefault(e.condition, []).append(e)
    return groups


def _unreachable_reason(goal_dnf, reached: set[GroundAtom], constant: set[GroundAtom]) -> str:
    if not goal_dnf:
        return "the goal is false in every state (it contradicts the static facts)"
    missing = []
    for pos, neg in goal_dnf:
        lacking = sorted(pos - reached)
        if lacking:
            missing.append(atom_str(lacking[0]))
        else:
            missing.append("(not " + atom_str(sorted(neg & constant)[0]) + ")")
    unique = list(dict.fromkeys(missing))
    return "goal unreachable in the delete relaxation: " + (
        f"{unique[0]} can never be achieved" if len(unique) == 1 else "no goal set is reachable (" + ", ".join(unique[:5]) + ")"
    )
