"""Training data for any domain, with no hand-written templates: sampled goals, generic phrasings.

For a folder with ``domain.pddl`` and ``problems/*.pddl`` (scenes are planned symbolically):

1. **Goals** are sampled from states reachable from each problem's initial state: a random
   walk of 1-``MAX_WALK`` applicable skills, then 1-4 of the literals it changed: atoms it
   made true, or the negation of atoms it made false (``not lamp-on(lamp2)``), never one
   that holds initially; or one made-true atom with an object replaced by "any object of
   its type" (an existential goal). Most one-step goals are dropped (``ONE_STEP_KEPT``):
   next-skill data where ``done()`` follows every first step teaches SayCan to stop there.
2. **Wording** comes from :mod:`tamp.llm.train.phrasing` (SayCan's seven families, generic
   frames) through :mod:`tamp.llm.planners.verbalise` (``:text`` templates, else the names).
3. **Labels** are the project's BFS plans (symbolic); the examples are those of
   :mod:`tamp.llm.train.data` (goal set, next skill per step, whole plan), so the planners
   score exactly these strings.

Training instances use walk seeds from ``TRAIN_SEED``, held-out ones from ``HELDOUT_SEED``
with held-out frames only.
"""

from __future__ import annotations

import dataclasses
import random
import sys
import time
from pathlib import Path

from tamp.errors import TampError
from tamp.lang import load_domain, load_problem
from tamp.llm.planners.parsing import is_negative, negative, pddl_literal, positive
from tamp.llm.planners.state import Symbolic
from tamp.llm.train.data import (HELDOUT_SEED, TRAIN_SEED, Dataset, DataStats, examples_of, goal_examples_of,
                                labelled, scene_templates, with_goal)  # fmt: skip
from tamp.llm.train.leakage import find_leaks, protected_instructions
from tamp.llm.train.phrasing import ANY_WORDS, FRAMES, join, say
from tamp.llm.train.templates import Instance
from tamp.llm.planners.verbalise import Words
from tamp.model import Problem

MAX_WALK = 8
PLAN_TIME_LIMIT = 5.0  # seconds of symbolic BFS per instance; slower ones are dropped
SIZES = (1, 1, 2, 2, 2, 3, 3, 4)  # how many literals a goal asks for
NEGATIVE_WEIGHT = 0.25  # a made-false atom's chance of being asked for, against its made-true peer
ONE_STEP_KEPT = 0.35  # the share of goals with a one-step plan that are kept
STEP_RATE = 0.35  # the share of one-step goals said as their skill (family "step")
SOURCE = "sampled goals, generic phrasings (tamp.llm.train.sampled)"

Atom = tuple[str, ...]


def walk(symbolic: Symbolic, rng: random.Random) -> int:
    """The state after a random walk of 1-``MAX_WALK`` applicable skills from the initial state."""
    state = symbolic.init
    for _ in range(rng.randint(1, MAX_WALK)):
        steps = symbolic.applicable(state)
        if not steps:
            break
        state = symbolic.apply(state, rng.choice(steps))
    return state


def _weight(literal: Atom) -> float:
    atom = positive(literal)
    weight = (0.3, 1.0, 2.0, 2.0)[min(len(atom) - 1, 3)]  # goals are mostly about objects' relations
    return weight * NEGATIVE_WEIGHT if is_negative(literal) else weight


def changed_atoms(symbolic: Symbolic, state: int) -> list[Atom]:
    """The literals ``state`` makes true that were false initially: the atoms it holds that
    did not hold, then the negations of the atoms that held and no longer do."""
    return symbolic.atoms(state & ~symbolic.init) + [negative(a) for a in symbolic.atoms(symbolic.init & ~state)]


def pick_atoms(changed: list[Atom], rng: random.Random) -> list[Atom]:
    pool, out = list(changed), []
    for _ in range(min(rng.choice(SIZES), len(pool))):
        atom = rng.choices(pool, weights=[_weight(a) for a in pool])[0]
        pool.remove(atom)
        out.append(atom)
    return out


pddl_atom = pddl_literal


def describe(problem: Problem, words: Words, obj: str, init_atoms: list[Atom]) -> str | None:
    """A description of ``obj`` that only it fits: ``the robot`` (its type's one object) or
    ``the ball that is at room a`` (an initial atom no other object of its type has)."""
    objects = problem.all_objects()
    kind = objects.get(obj, "object")
    peers = [o for o, t in objects.items() if t == kind and o != obj]
    noun = words.type_words(obj)
    if not peers:
        return f"the {noun}"
    initially = set(init_atoms)
    for atom in init_atoms:
        if len(atom) < 2 or atom[1] != obj:
            continue
        twins = [p for p in peers if (atom[0], p, *atom[2:]) in initially]
        text = words.atom(atom, {obj: "\x00"})
        if not twins and text.startswith("\x00 "):
            return f"the {noun} that {text[2:]}"
    return None


def counted(problem: Problem, words: Words, atoms: list[Atom]) -> str | None:
    """``all three balls are at room b`` when ``atoms`` differ only in their first object, of one type."""
    if (len(atoms) < 2 or len({(a[0], *a[2:]) for a in atoms}) != 1 or any(len(a) < 2 for a in atoms)
            or any(is_negative(a) for a in atoms)):  # fmt: skip
        return None
    objects = problem.all_objects()
    subjects = [a[1] for a in atoms]
    kinds = {objects.get(s) for s in subjects}
    if len(kinds) != 1:
        return None
    everyone = [o for o, t in objects.items() if t in kinds]
    noun = words.type_words(subjects[0])
    number = {2: "two", 3: "three", 4: "four"}.get(len(subjects), str(len(subjects)))
    if len(everyone) == len(subjects):
        group = f"both {noun}s" if len(subjects) == 2 else f"all {number} {noun}s"
    else:
        group = f"the {number} {noun}s " + join([words.obj(s) for s in subjects])
    text = words.atom(atoms[0], {subjects[0]: "\x00"})
    return text.replace("\x00 is ", "\x00 are ").replace("\x00", group) if "\x00" in text else None


def sample_instance(problem: Problem, symbolic: Symbolic, rng: random.Random, heldout: bool) -> Instance | None:
    """One sampled goal of ``problem`` with its instruction in a family that fits it."""
    changed = changed_atoms(symbolic, walk(symbolic, rng))
    if not changed:
        return None
    atoms = pick_atoms(changed, rng)
    words = Words(problem, split=rng.random() < 0.7)
    init = symbolic.atoms(symbolic.init)
    goal = "(and " + " ".join(pddl_atom(a) for a in atoms) + ")"
    family = rng.choice(_fitting(atoms))
    text = ""
    if family == "count":
        text = counted(problem, words, atoms) or ""
        text = say(family, atoms, words, rng, heldout, count=text) if text else ""
    elif family == "described":
        obj = atoms[0][1]
        description = describe(problem, words, obj, init)
        text = say(family, atoms, words, rng, heldout, say_as={obj: description}) if description else ""
    elif family == "exists":
        atom, obj = atoms[0], atoms[0][1]
        kind = problem.all_objects().get(obj, "object")
        variables = " ".join("?x" if a == obj else a for a in atom[1:])
        goal = f"(exists (?x - {kind}) ({atom[0]} {variables}))"
        text = say(family, [atom], words, rng, heldout, say_as={obj: f"{rng.choice(ANY_WORDS)} {words.type_words(obj)}"})
    else:
        text = say(family, atoms, words, rng, heldout)
    if not text:
        family, text = "make-sure", say("make-sure", atoms, words, rng, heldout)
    return Instance(family, FRAMES[family][0], text, goal, {}, heldout)


def _fitting(atoms: list[Atom]) -> list[str]:
    out = ["imperative", "polite", "make-sure", "structured"]
    if len(atoms) > 1:
        out += ["list", "ordering", "count"]
    if len(atoms) == 1 and len(atoms[0]) > 1 and not is_negative(atoms[0]):
        out += ["described", "exists"]
    return out


def step_instance(problem: Problem, instance: Instance, steps, rng: random.Random) -> Instance:
    """A one-step goal said as its skill (``pick up red from the table``), family ``step``."""
    last = steps[-1]
    words = Words(problem, split=rng.random() < 0.7)
    text = say("step", [], words, rng, instance.heldout, step=words.step(last.skill, tuple(last.args)))
    return dataclasses.replace(instance, family="step", saycan=FRAMES["step"][0], instruction=text)


def aliases(problem: Problem) -> dict[str, list[str]]:
    """Each object's split name, for the goal targets' mention order."""
    words = Words(problem, split=True)
    return {o: [words.obj(o)] for o in problem.all_objects() if words.obj(o) != o}


def generate(domain_dir: str | Path, n_train: int, n_heldout: int, seed: int = 0, log=sys.stderr,
             phrasings: int = 2, goals_only: bool = False, name: str | None = None) -> Dataset:  # fmt: skip
    """``n_train`` training and ``n_heldout`` held-out sampled instances of the folder's problems
    (see the module doc); examples as :func:`tamp.llm.train.data.generate` makes them."""
    domain_dir = Path(domain_dir)
    if not (domain_dir / "domain.pddl").is_file():
        raise TampError(f"{domain_dir}: no domain.pddl")
    domain = load_domain(domain_dir / "domain.pddl")
    problems = [p for p in (_symbolic(path, domain) for path in scene_templates(domain_dir)) if p is not None]
    if not problems:
        raise TampError(f"{domain_dir}: no problem in problems/ can be grounded")
    protected = protected_instructions(domain_dir)
    names = {o.lower() for p, _ in problems for o in p.all_objects()}
    rng = random.Random(f"{name or domain_dir.name}:{seed}")
    started, stats = time.perf_counter(), DataStats()
    data: dict[bool, list] = {False: [], True: []}
    for heldout, wanted, first in ((False, n_train, TRAIN_SEED), (True, n_heldout, HELDOUT_SEED)):
        made = attempt = 0
        while made < wanted and attempt < 5 * wanted + 20:
            attempt += 1
            problem, symbolic = problems[attempt % len(problems)]
            instance = sample_instance(problem, symbolic, rng, heldout)
            if instance is None:
                continue
            if find_leaks([instance.instruction], protected, names):
                stats.dropped_leak += 1
                continue
            task = with_goal(problem, instance, SOURCE)
            result = labelled(task, seed, stats, time_limit=PLAN_TIME_LIMIT)
            if result is None:
                continue
            if len(result.steps) == 1 and rng.random() >= ONE_STEP_KEPT:
                stats.dropped_trivial += 1
                continue
            if len(result.steps) == 1 and rng.random() < STEP_RATE:
                said = step_instance(problem, instance, result.steps, rng)
                if not find_leaks([said.instruction], protected, names):
                    instance = said
                    task = dataclasses.replace(task, instruction=instance.instruction)
            others = [] if heldout else _others(problem, instance, rng, phrasings)
            kept = [o for o in others if not find_leaks([o.instruction], protected, names)]
            stats.dropped_leak += len(others) - len(kept)
            others = kept
            stem = Path(problem.file or "").stem or domain_dir.name
            walk_seed = first + seed * 100000 + attempt
            exs = (goal_examples_of(task, result.steps, instance, stem, walk_seed, others) if goals_only
                   else examples_of(task, result, instance, stem, walk_seed, others))  # fmt: skip
            data[heldout].extend(exs)
            made += 1
            stats.record(instance.family, exs)
        stats.made(heldout, made)
        if log is not None:
            print(f"data: {domain_dir.name}: {'held-out' if heldout else 'training'} {made}/{wanted} instances, "
                  f"{time.perf_counter() - started:.0f} s", file=log, flush=True)  # fmt: skip
    stats.seconds = round(time.perf_counter() - started, 1)
    return Dataset(data[False], data[True], stats, SOURCE)


def _others(problem: Problem, instance: Instance, rng: random.Random, k: int) -> list[Instance]:
    """Up to ``k`` other phrasings of the same goal (families that fit it, same goal text)."""
    if instance.family in ("exists", "count", "described", "step") or k <= 0:
        return []
    from tamp.lang import parse_formula

    atoms = goal_literals(parse_formula(instance.goal))
    if not atoms:
        return []
    out = []
    for family in rng.sample(["imperative", "polite", "make-sure", "structured"], k=min(k, 4)):
        words = Words(problem, split=rng.random() < 0.7)
        out.append(dataclasses.replace(instance, family=family, saycan=FRAMES[family][0],
                                       instruction=say(family, atoms, words, rng, False)))  # fmt: skip
    return out


def goal_literals(formula) -> list[Atom]:
    """The ground literals of a conjunctive goal (``(not (p a))`` as ``negative``), in order."""
    from tamp.model.formulas import Atom as AtomFormula, Not

    out = []
    for part in getattr(formula, "parts", (formula,)):
        negated = isinstance(part, Not)
        part = part.arg if negated else part
        if isinstance(part, AtomFormula) and all(isinstance(x, str) for x in part.args):
            atom = (part.predicate, *part.args)
            out.append(negative(atom) if negated else atom)
    return out


def _symbolic(path: Path, domain) -> tuple[Problem, Symbolic] | None:
    """The problem without its scene, grounded; None when it cannot be loaded."""
    try:
        problem = load_problem(path, domain)
        problem = dataclasses.replace(problem, initial_scene=None) if getattr(problem, "initial_scene", None) else problem
        return problem, Symbolic(problem)
    except TampError:
        return None


__all__ = ["MAX_WALK", "SOURCE", "aliases", "changed_atoms", "counted", "describe", "generate", "pick_atoms",
           "sample_instance", "walk"]  # fmt: skip
