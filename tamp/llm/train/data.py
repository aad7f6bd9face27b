"""Training data: template instructions in randomised scenes, labelled by BFS with geometric verification.

Each instance (a scene template sampled with a seed, one family's instruction and goal)
gives, in the exact strings the LLM planners score (:mod:`tamp.llm.planners.prompts`, with the
domain's header and no few-shot examples):

- ``goals``: the goal-set prompt and the disjunct of the goal's DNF that the verified plan
  reaches, as ``['atom', ...]]``, its atoms sorted, or (``goal_order="mention"``) in the
  order the instruction names their objects (:func:`mention_order`);
- ``next``: at every step of the verified plan (and after its last, ``'done()'``) the plan
  prompt with the relationships of the verified scene at that step and the executed
  skills, and the next skill as the list continuation;
- ``plan``: the whole plan as the continuation of ``Robot action sequence: [``.

With ``goal_shown`` (a fraction of the instances, ``GOAL_SHOWN``), the ``next`` and ``plan``
prompts also show the reached goal set (``Goal predicate set: [['atom', ...]]``), as
Text2Motion shows its predicted set: the model learns next skills both from the
instruction alone (SayCan) and given a goal set (Text2Motion). ``training.json`` records
the fraction, which tells the planners the adapter knows both forms.

Training scenes use seeds from ``TRAIN_SEED`` on, held-out ones from ``HELDOUT_SEED`` on;
the benchmark's seeds (0-9) are never used.
"""

from __future__ import annotations

import ast
import dataclasses
import math
import random
import sys
import time
from dataclasses import dataclass, field
from pathlib import Path

from tamp.errors import TampError
from tamp.lang import check_problem, load_domain, load_problem, parse_formula
from tamp.llm.planners import prompts
from tamp.llm.planners.parsing import Vocabulary, find_word, negative
from tamp.llm.planners.state import Symbolic, objects_of, scene_atoms
from tamp.model import Problem
from tamp.plan import Plan, Step
from tamp.llm.train.leakage import find_leaks, protected_instructions
from tamp.llm.train.templates import Instance, Templates, instantiate, load_templates, rephrase

TRAIN_SEED = 1000
HELDOUT_SEED = 5000
PLAN_TIME_LIMIT = 20.0  # seconds of BFS + verification per instance; slower instances are dropped
FAMILY_RETRIES = 3  # more scenes a family gets after a dropped instance before another family is drawn
GOAL_SHOWN = 0.5  # the fraction of instances whose next/plan prompts show the goal set
GOAL_ORDERS = ("sorted", "mention")  # how a goal target lists its atoms (see order_goal_targets)


class FamilyDraw:
    """The family of each next instance: drawn uniformly, except that a family whose last
    instance was dropped (no binding in the scene, leaking, unsolved within
    ``PLAN_TIME_LIMIT``, trivial) is drawn again, for up to ``retries`` more scenes, until
    :meth:`settle`. Without the retries the families BFS fails on most got a fraction of the
    others' share (TableEnv data of 2026-12-21: 68 instances dropped as unsolved; push-under,
    rack-then-under, structured-atoms and out-of-reach-named got 3 to 5 instances each,
    against 12 on average; with them, 2026-12-23, 216 instances: 4 to 8 each, against 5.7)."""

    def __init__(self, families: list, rng: random.Random, retries: int = FAMILY_RETRIES):
        self.families, self.rng, self.retries = families, rng, retries
        self.pending: tuple | None = None  # (family, scenes it has had)

    def next(self):
        family, tries = self.pending or (self.rng.choice(self.families), 0)
        self.pending = (family, tries + 1) if tries < self.retries else None
        return family

    def settle(self) -> None:
        """The family got its instance (or fits no scene): the next one is drawn afresh."""
        self.pending = None


@dataclass
class Example:
    """One scored string pair: ``prompt`` and the ``target`` continuation the model learns.

    ``options``: the valid alternatives the planners score against the target (for ``next``
    the applicable skills and done; for ``goals`` the candidate atoms)."""

    kind: str  # goals | next | plan
    prompt: str
    target: str
    options: list[str] = field(default_factory=list)
    family: str = ""
    saycan: str = ""
    scene: str = ""
    seed: int = 0
    heldout: bool = False
    instruction: str = ""
    gold: list[str] = field(default_factory=list)  # goals: the atoms; plan: the skills


@dataclass
class DataStats:
    instances: int = 0
    heldout_instances: int = 0
    dropped_unsolved: int = 0
    dropped_trivial: int = 0
    dropped_leak: int = 0
    seconds: float = 0.0
    by_family: dict[str, int] = field(default_factory=dict)
    by_kind: dict[str, int] = field(default_factory=dict)

    def record(self, family: str, examples: list) -> None:
        """One instance of ``family`` kept, with its ``examples``."""
        self.by_family[family] = self.by_family.get(family, 0) + 1
        for e in examples:
            self.by_kind[e.kind] = self.by_kind.get(e.kind, 0) + 1

    def made(self, heldout: bool, n: int) -> None:
        if heldout:
            self.heldout_instances = n
        else:
            self.instances = n


@dataclass
class Dataset:
    train: list[Example]
    heldout: list[Example]
    stats: DataStats
    templates: str


def scene_templates(domain_dir: Path) -> list[Path]:
    files = sorted(Path(domain_dir).glob("problems/*.pddl"))
    if not files:
        raise TampError(f"{domain_dir}: no problems/*.pddl to use as scene templates")
    return files


def with_goal(problem: Problem, instance: Instance, source: str) -> Problem:
    """``problem`` with the instance's instruction and goal (checked against the domain)."""
    try:
        goal = parse_formula(instance.goal)
        new = dataclasses.replace(problem, goal=goal, instruction=instance.instruction, source=None)
        return check_problem(new)
    except TampError as err:
        raise TampError(f"{source}: family {instance.family!r}: goal {instance.goal}: {err.message}") from None


@dataclass
class Strings:
    """The prompt parts shared by every example of one instance."""

    fewshot: prompts.FewShot
    objects: list[str]
    vocab: Vocabulary
    symbolic: Symbolic


def _strings(problem: Problem) -> Strings:
    header = prompts.load_fewshot(problem).header
    return Strings(prompts.FewShot(header=header, examples=[]), objects_of(problem), Vocabulary(problem), Symbolic(problem))


def initial_relations(problem: Problem, strings: Strings) -> list[str]:
    """The relationships shown before the first step: the classifiers' atoms of the initial
    scene, as :class:`tamp.llm.planners.common.Run` shows them, or the symbolic initial state."""
    surf = strings.vocab.atom_surface
    if getattr(problem, "initial_scene", None) is None:
        return [surf(a) for a in strings.symbolic.atoms(strings.symbolic.init)]
    return [surf(a) for a in scene_atoms(problem, problem.initial_scene)]


def step_relations(problem: Problem, plan: Plan, strings: Strings) -> list[list[str]]:
    """The relationships shown before each step and after the last (len(plan) + 1 lists).

    With a scene: the classifiers' atoms of the verified scene at that point (the initial
    scene, then each step's recorded scene), as :class:`tamp.llm.planners.common.Run` shows them;
    without: the symbolic state."""
    surf = strings.vocab.atom_surface
    out = [initial_relations(problem, strings)]
    if getattr(problem, "initial_scene", None) is None:
        state = strings.symbolic.init
        for step in plan.steps:
            state = strings.symbolic.apply(state, step)
            out.append([surf(a) for a in strings.symbolic.atoms(state)])
        return out
    from tamp.verify.replay import scene_from_data

    geometry = plan.geometry or {}
    robot = geometry.get("robot")
    scenes = [scene_from_data(s["scene"], robot) for s in geometry.get("steps", [])[1:]]
    if plan.steps:
        scenes.append(scene_from_data(geometry["final_scene"], robot))
    return out + [[surf(a) for a in scene_atoms(problem, scene)] for scene in scenes]


def reached_goal(strings: Strings, steps: list[Step]) -> list[str]:
    """The atoms (sorted text) of the first goal disjunct that holds after ``steps``."""
    task = strings.symbolic.task
    state = task.init
    for step in steps:
        state = strings.symbolic.apply(state, step)
    goals = [g for g in task.goals if g.holds(state)] or task.goals
    surface = strings.vocab.atom_surface
    return (sorted(surface(task.facts[i]) for i in goals[0].pos)
            + sorted(surface(negative(task.facts[i])) for i in goals[0].neg))  # fmt: skip


def mention_order(atoms: list[str], instruction: str, objects: list[str],
                  aliases: dict[str, list[str]] | None = None) -> list[str]:  # fmt: skip
    """``atoms`` (surface text, ``'on(red, rack)'``) in the order ``instruction`` first names
    their objects (by name or by one of its ``aliases``, the lexicon's other words for it):
    by the earliest-named argument, then the other; atoms whose objects it does not name
    come last, by the objects' scene order (``objects``), and atoms without objects after them.

    The hypothesis: a goal set written in the instruction's order is a copy, while the sorted
    order asks a 135M model to reorder what it read ("on(green, red); on(yellow, blue);
    on(blue, purple)" was decoded as ``on(green, red)``, ``on(yellow, purple)``)."""
    scene = {name: i for i, name in enumerate(objects)}

    def named_at(name: str) -> float:
        words = [name, *(aliases or {}).get(name, [])]
        found = [find_word(instruction, w) for w in words]
        return min((float(f.start()) for f in found if f), default=math.inf)

    def key(atom: str):
        args = [a.strip() for a in atom[atom.index("(") + 1 : atom.rindex(")")].split(",") if a.strip()]
        named = sorted(named_at(a) for a in args) + [math.inf, math.inf]
        return named[0], named[1], not args, [scene.get(a, len(scene)) for a in args], atom

    return sorted(atoms, key=key)


def order_goal_targets(dataset: Dataset, order: str, aliases: dict[str, list[str]] | None = None) -> Dataset:
    """``dataset`` with each goal-set target listing its (sorted) gold atoms in ``order``:
    ``sorted`` as generated, or ``mention`` (:func:`mention_order`, the objects read from the
    prompt's scene-object line). Only the target changes; a saved file of either order
    gives the same examples."""
    if order not in GOAL_ORDERS:
        raise TampError(f"goal order must be one of {', '.join(GOAL_ORDERS)}, not {order!r}")

    def ordered(e: Example) -> Example:
        if e.kind != "goals":
            return e
        atoms = sorted(e.gold)
        if order == "mention":
            line = next(l for l in e.prompt.splitlines() if l.startswith(OBJECTS_LINE))
            atoms = mention_order(atoms, e.instruction, ast.literal_eval(line[len(OBJECTS_LINE):]), aliases)
        return dataclasses.replace(e, target=goal_target(atoms))

    return dataclasses.replace(dataset, train=[ordered(e) for e in dataset.train],
                               heldout=[ordered(e) for e in dataset.heldout])  # fmt: skip


OBJECTS_LINE = "Available scene objects: "  # as tamp.llm.planners.prompts.build writes it


def goal_target(atoms: list[str]) -> str:
    return "[" + ", ".join(repr(a) for a in atoms) + "]]"


def plan_target(skills: list[str]) -> str:
    return ", ".join(repr(s) for s in [*skills, "done()"]) + "]"


def examples_of(problem: Problem, plan: Plan, instance: Instance, scene: str, seed: int,
                rephrasings: list[Instance] = (), goal_shown: bool = False) -> list[Example]:  # fmt: skip
    """The goal-set, next-skill and whole-plan examples of one verified plan; then, for each
    of ``rephrasings`` (the instance in other phrasings), its goal-set and first next-skill
    examples, from the same scenes and labels. ``goal_shown``: the next-skill and plan
    prompts show the reached goal set (see the module doc)."""
    s = _strings(problem)
    relations = step_relations(problem, plan, s)
    skills = [s.vocab.surface(step.skill, step.args) for step in plan.steps]
    meta = _meta(instance, scene, seed)
    atoms = reached_goal(s, list(plan.steps))
    out = [_goal_example(s, relations[0], instance.instruction, atoms, meta)]
    shown = [atoms] if goal_shown else None
    state = s.symbolic.init
    for k in range(len(skills) + 1):
        executed = skills[:k]
        prompt = prompts.build(s.fewshot, "plan", s.objects, relations[k], instance.instruction, goals=shown,
                               executed=executed)  # fmt: skip
        applicable = [s.vocab.surface(a.skill, a.args) for a in s.symbolic.applicable(state)]
        options = prompts.next_options(executed, applicable, done=True)
        if k < len(skills):
            target = prompts.next_options(executed, [skills[k]], done=False)[0]
            state = s.symbolic.apply(state, plan.steps[k])
        else:
            target = prompts.next_options(executed, [], done=True)[-1]
        out.append(Example("next", prompt, target, options, **meta))
    whole = prompts.build(s.fewshot, "plan", s.objects, relations[0], instance.instruction, goals=shown)
    out.append(Example("plan", whole, plan_target(skills), gold=skills, **meta))
    goals, first = out[0], out[1]
    for other in rephrasings:
        text = other.instruction
        out.append(_rephrased(s, goals, relations[0], text))
        out.append(dataclasses.replace(first, prompt=prompts.build(s.fewshot, "plan", s.objects, relations[0], text,
                                                                   goals=shown, executed=[]), instruction=text))  # fmt: skip
    return out


def _meta(instance: Instance, scene: str, seed: int) -> dict:
    """The fields every example of ``instance`` carries besides its prompt and target."""
    return dict(family=instance.family, saycan=instance.saycan, scene=scene, seed=seed, heldout=instance.heldout,
                instruction=instance.instruction)  # fmt: skip


def _goal_example(s: Strings, relations: list[str], instruction: str, atoms: list[str], meta: dict) -> Example:
    from tamp.llm.planners.decoding import literals

    candidates = sorted({s.vocab.atom_surface(f) for f in literals(s.symbolic.task)})
    return Example("goals", prompts.build(s.fewshot, "goals", s.objects, relations, instruction), goal_target(atoms),
                   candidates, gold=atoms, **meta)  # fmt: skip


def _rephrased(s: Strings, goals: Example, relations: list[str], instruction: str) -> Example:
    """A goal-set example asked in another phrasing (same scene and label)."""
    return dataclasses.replace(goals, prompt=prompts.build(s.fewshot, "goals", s.objects, relations, instruction),
                               instruction=instruction)  # fmt: skip


def goal_examples_of(problem: Problem, steps: list[Step], instance: Instance, scene: str, seed: int,
                     rephrasings: list[Instance] = ()) -> list[Example]:  # fmt: skip
    """The goal-set examples alone of one instance and its ``rephrasings``: the disjunct that
    ``steps`` (a symbolic plan suffices) reaches, asked with the initial relationships as the
    planners show them (:func:`initial_relations`)."""
    s = _strings(problem)
    relations = initial_relations(problem, s)
    meta = _meta(instance, scene, seed)
    first = _goal_example(s, relations, instance.instruction, reached_goal(s, list(steps)), meta)
    return [first] + [_rephrased(s, first, relations, o.instruction) for o in rephrasings]


def object_names(domain_dir: Path, templates: Templates) -> set[str]:
    """Every object name of the scene templates and classes (masked in leakage checks)."""
    names = {o for members in templates.classes.values() for o in members}
    domain = load_domain(Path(domain_dir) / "domain.pddl")
    for path in scene_templates(domain_dir):
        try:
            names |= set(load_problem(path, domain).all_objects())
        except TampError:
            continue
    return {n.lower() for n in names}


def generate(domain_dir: str | Path, n_train: int, n_heldout: int, seed: int = 0, log=sys.stderr,
             phrasings: int = 0, goals_only: bool = False) -> Dataset:
    """``n_train`` training and ``n_heldout`` held-out instances' examples (see the module doc).

    ``phrasings``: each training instance also gives the goal-set and first next-skill
    examples of up to this many other phrasings of its family (same scene, binding and
    verified plan), since goal translation is where the planners fail most and a planned
    instance is the expensive part.

    ``goals_only``: goal-set examples alone (:func:`goal_examples_of`), labelled by symbolic
    BFS (the scene is kept for the relationships the prompt shows, not planned in): a goal
    label needs only which disjunct some plan reaches, and without geometry an instance
    costs milliseconds instead of seconds, so goal-heavy data (to mix with full data in
    ``tamp train-llm --data``) and development sets are cheap."""
    domain_dir = Path(domain_dir)
    started = time.perf_counter()
    templates = load_templates(domain_dir)
    domain_file = domain_dir / "domain.pddl"
    if not domain_file.is_file():
        raise TampError(f"{domain_dir}: no domain.pddl")
    domain = load_domain(domain_file)
    scenes = scene_templates(domain_dir)
    protected = protected_instructions(domain_dir)
    names = object_names(domain_dir, templates)
    rng = random.Random(seed)
    stats = DataStats()
    data: dict[bool, list[Example]] = {False: [], True: []}
    for heldout, wanted, first_seed in ((False, n_train, TRAIN_SEED), (True, n_heldout, HELDOUT_SEED)):
        made, attempt = 0, 0
        draw = FamilyDraw([f for f in templates.families if f.heldout or not heldout], rng)
        while made < wanted and attempt < 4 * wanted + 20:
            scene_seed = first_seed + seed * 100000 + attempt
            attempt += 1
            # A family first, then a scene it fits: every family gets its share of the data.
            family = draw.next()
            fitting = [p for p in scenes if family.fits_scene(p.stem)]
            if not fitting:
                draw.settle()
                continue
            path = rng.choice(fitting)
            problem = load_problem(path, domain, seed=scene_seed)
            instance = instantiate(family, problem, templates.classes, rng, heldout, templates.lexicon)
            if instance is None:
                continue
            if find_leaks([instance.instruction], protected, names):
                stats.dropped_leak += 1
                continue
            task_problem = with_goal(problem, instance, templates.source)
            planned = dataclasses.replace(task_problem, initial_scene=None) if goals_only else task_problem
            result = labelled(planned, scene_seed, stats, log, f"{instance.family} in {path.stem} seed {scene_seed}")
            if result is None:
                continue
            others = [] if heldout else rephrase(family, instance, rng, phrasings, templates.lexicon)
            kept = [o for o in others if not find_leaks([o.instruction], protected, names)]
            stats.dropped_leak += len(others) - len(kept)
            if goals_only:
                exs = goal_examples_of(task_problem, result.steps, instance, path.stem, scene_seed, kept)
            else:
                exs = examples_of(task_problem, result, instance, path.stem, scene_seed, kept,
                                  goal_shown=rng.random() < GOAL_SHOWN)  # fmt: skip
            data[heldout].extend(exs)
            made += 1
            draw.settle()
            stats.record(instance.family, exs)
            if log is not None and (made % 10 == 0 or made == wanted):
                which = "held-out" if heldout else "training"
                print(f"data: {which} {made}/{wanted} instances, {len(data[heldout])} examples, "
                      f"{time.perf_counter() - started:.0f} s", file=log, flush=True)  # fmt: skip
        stats.made(heldout, made)
    stats.seconds = round(time.perf_counter() - started, 1)
    return Dataset(data[False], data[True], stats, templates.source)


def labelled(problem: Problem, seed: int, stats: DataStats, log=None, what: str = "",
             time_limit: float = PLAN_TIME_LIMIT) -> Plan | None:  # fmt: skip
    """BFS's plan for ``problem``; None (counted in ``stats``) when it is unsolved or empty."""
    from tamp.planning import plan as run_planner

    result = run_planner(problem, "bfs", seed=seed, time_limit=time_limit)
    if not result.solved:
        stats.dropped_unsolved += 1
        if log is not None:
            print(f"data: dropped {what}: {result.reason}"[:300], file=log, flush=True)
        return None
    if not result.steps:
        stats.dropped_trivial += 1
        return None
    return result


def save(dataset: Dataset, path: str | Path) -> None:
    """The dataset as JSON lines: a header line, then one example per line."""
    import json

    with open(path, "w") as out:
        out.write(json.dumps({"stats": dataclasses.asdict(dataset.stats), "templates": dataset.templates}) + "\n")
        for e in [*dataset.train, *dataset.heldout]:
            out.write(json.dumps(dataclasses.asdict(e)) + "\n")


def load(path: str | Path) -> Dataset:
    import json

    lines = Path(path).read_text().splitlines()
    if not lines:
        raise TampError(f"{path}: an empty data file")
    try:
        head = json.loads(lines[0])
        examples = [Example(**json.loads(line)) for line in lines[1:] if line.strip()]
        stats = DataStats(**head["stats"])
    except (ValueError, TypeError, KeyError) as exc:
        raise TampError(f"{path}: not a data file written by tamp train-llm ({exc})") from None
    return Dataset([e for e in examples if not e.heldout], [e for e in examples if e.heldout], stats, head.get("templates", ""))


def drop_leaks(dataset: Dataset, domain_dir: str | Path) -> tuple[Dataset, int]:
    """``dataset`` without the instances whose instruction leaks a protected one as of now (a data
    file may predate a benchmark file), and how many instructions were dropped."""
    from tamp.llm.train.templates import FILE

    has_templates = (Path(domain_dir) / FILE).is_file()
    templates = load_templates(domain_dir) if has_templates else Templates([], {}, "")
    protected = protected_instructions(domain_dir)
    names = object_names(Path(domain_dir), templates)
    texts = {e.instruction for e in [*dataset.train, *dataset.heldout]}
    leaked = {leak.text for leak in find_leaks(texts, protected, names)}
    if not leaked:
        return dataset, 0
    keep = lambda examples: [e for e in examples if e.instruction not in leaked]  # noqa: E731
    stats = dataclasses.replace(dataset.stats, dropped_leak=dataset.stats.dropped_leak + len(leaked))
    return Dataset(keep(dataset.train), keep(dataset.heldout), stats, dataset.templates), len(leaked)


def merge(datasets: list[Dataset]) -> Dataset:
    """One dataset of several (e.g. runs with different ``seed``), counts added."""
    stats = DataStats()
    for d in datasets:
        for name in ("instances", "heldout_instances", "dropped_unsolved", "dropped_trivial", "dropped_leak"):
            setattr(stats, name, getattr(stats, name) + getattr(d.stats, name))
        stats.seconds = round(stats.seconds + d.stats.seconds, 1)
        for mine, theirs in ((stats.by_family, d.stats.by_family), (stats.by_kind, d.stats.by_kind)):
            for k, v in theirs.items():
                mine[k] = mine.get(k, 0) + v
    return Dataset([e for d in datasets for e in d.train], [e for d in datasets for e in d.heldout], stats,
                   datasets[0].templates if datasets else "")  # fmt: skip


__all__ = ["GOAL_SHOWN", "drop_leaks", "labelled", "load", "merge", "save", "Dataset", "DataStats", "Example", "FAMILY_RETRIES", "FamilyDraw", "HELDOUT_SEED", "TRAIN_SEED", "examples_of", "generate", "goal_examples_of", "goal_target", "mention_order", "order_goal_targets", "GOAL_ORDERS",
           "initial_relations", "plan_target", "step_relations", "with_goal"]  # fmt: skip
