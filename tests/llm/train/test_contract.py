"""The training strings are exactly the strings the LLM planners score (the prompt contract).

A planner run (:class:`tamp.llm.planners.common.Run`) is stepped through the verified BFS plan;
its prompts, built from its own relationships and executed skills, must equal the examples'.
"""

from __future__ import annotations

import ast
import dataclasses
import random
from pathlib import Path

import pytest

import tamp
from tamp.llm.backends.local import LocalModel
from tamp.llm.planners import prompts
from tamp.llm.planners.common import Run
from tamp.llm.train.data import (Dataset, DataStats, examples_of, generate, goal_examples_of, mention_order, order_goal_targets,
                                with_goal)
from tamp.llm.train.templates import instantiate, load_templates, rephrase

ROOT = Path(__file__).resolve().parents[3]
TABLE = ROOT / "domains" / "tableenv"


@pytest.fixture(scope="module")
def model():
    return LocalModel(adapter="none", dtype="float32")


@pytest.mark.parametrize("task, family, seed", [
    ("task2-table-then-under", "table-then-under", 1000),  # push with the hook
    ("task4-out-of-reach", "out-of-reach-named", 1001),  # the pull plan only verification finds
    ("task6-primary-to-rack", "two-primary-to-rack", 1002),  # a DNF goal: the reached disjunct
])
def test_examples_equal_the_planner_prompts(model, task, family, seed):
    t = load_templates(TABLE)
    domain = tamp.load_domain(TABLE / "domain.pddl")
    problem = tamp.load_problem(TABLE / "problems" / f"{task}.pddl", domain, seed=seed)
    fam = next(f for f in t.families if f.name == family)
    instance = instantiate(fam, problem, t.classes, random.Random(seed))
    task_problem = with_goal(problem, instance, "test")
    plan = tamp.plan(task_problem, "bfs", seed=seed)
    assert plan.solved and plan.steps
    examples = examples_of(task_problem, plan, instance, task, seed)
    goals, *nexts, whole = examples
    assert goals.kind == "goals" and whole.kind == "plan" and all(e.kind == "next" for e in nexts)
    assert len(nexts) == len(plan.steps) + 1

    run = Run(task_problem, "train", model, seed, None)
    fs = prompts.FewShot(header=run.session.fewshot.header, examples=[])
    node = run.root()
    for k, example in enumerate(nexts):
        executed = run.executed_text(node)
        assert example.prompt == prompts.build(fs, "plan", run.objects, run.relations_text(node), instance.instruction,
                                               executed=executed)  # fmt: skip
        if k < len(plan.steps):
            step = plan.steps[k]
            assert example.target == prompts.next_options(executed, [run.vocab.surface(step.skill, step.args)], done=False)[0]
            assert example.target in example.options
            node = run.extend(node, step, backtrack=True)
            assert not hasattr(node, "kind"), node  # a Rejection would mean the plan does not replay
        else:
            assert example.target == prompts.next_options(executed, [], done=True)[-1] == ", 'done()'"
    # with the goal shown (Text2Motion's prompts), the same prompts carry the reached goal set
    shown = examples_of(task_problem, plan, instance, task, seed, goal_shown=True)
    assert shown[0] == goals and len(shown) == len(examples)
    for example, plain in zip(shown[1:], examples[1:]):
        assert example.target == plain.target and example.prompt != plain.prompt
        assert example.prompt == plain.prompt.replace("Robot action sequence: [",
                                                      f"Goal predicate set: [{goals.target[:-1]}]\nRobot action sequence: [")
    root = run.root()
    assert goals.prompt == prompts.build(fs, "goals", run.objects, run.relations_text(root), instance.instruction)
    assert goals.prompt.endswith("Goal predicate set: [")
    assert whole.prompt == prompts.build(fs, "plan", run.objects, run.relations_text(root), instance.instruction)
    surfaces = [run.vocab.surface(s.skill, s.args) for s in plan.steps]
    assert whole.target == ", ".join(repr(s) for s in [*surfaces, "done()"]) + "]"
    # the goal target is one disjunct of the formal goal, the one the plan reaches, atoms sorted
    task_ = run.symbolic.task
    state = task_.init
    for s in plan.steps:
        state = run.symbolic.apply(state, s)
    reached = [sorted(run.vocab.atom_surface(task_.facts[i]) for i in g.pos) for g in task_.goals if g.holds(state)]
    assert goals.gold in reached
    assert goals.target == "[" + ", ".join(repr(a) for a in goals.gold) + "]]"
    assert all(a in goals.options for a in goals.gold)


@pytest.mark.parametrize("task, family, seed", [
    ("task2-table-then-under", "table-then-under", 1000),
    ("task6-primary-to-rack", "two-primary-to-rack", 1002),  # a DNF goal: the disjunct the plan reaches
])
def test_goal_only_examples_are_the_full_datas_goal_examples(task, family, seed):
    """``goals_only``: a symbolic plan labels the same goal example as the verified one (same
    prompt, scene relationships included, target and options), rephrasings likewise."""
    t = load_templates(TABLE)
    domain = tamp.load_domain(TABLE / "domain.pddl")
    problem = tamp.load_problem(TABLE / "problems" / f"{task}.pddl", domain, seed=seed)
    fam = next(f for f in t.families if f.name == family)
    rng = random.Random(seed)
    instance = instantiate(fam, problem, t.classes, rng)
    [other] = rephrase(fam, instance, rng, 1)
    task_problem = with_goal(problem, instance, "test")
    verified = tamp.plan(task_problem, "bfs", seed=seed)
    symbolic = tamp.plan(dataclasses.replace(task_problem, initial_scene=None), "bfs", seed=seed)
    assert verified.solved and symbolic.solved and symbolic.geometry is None
    full = [e for e in examples_of(task_problem, verified, instance, task, seed, [other]) if e.kind == "goals"]
    alone = goal_examples_of(task_problem, symbolic.steps, instance, task, seed, [other])
    assert len(alone) == 2 and alone == full
    assert "on(" in alone[0].prompt.split("Object relationships:")[1]  # the scene's relationships are shown


def test_goal_only_generation_gives_goal_examples_alone():
    data = generate(TABLE, 6, 2, seed=3, log=None, phrasings=2, goals_only=True)
    assert data.stats.instances == 6 and data.stats.heldout_instances == 2
    assert {e.kind for e in [*data.train, *data.heldout]} == {"goals"}
    assert len(data.train) > 6 and len(data.heldout) == 2  # rephrasings for training instances only
    assert all(e.target.endswith("]]") and set(e.gold) <= set(e.options) for e in data.train)


def test_goal_order_mention_follows_the_instruction_not_the_alphabet():
    """``--goal-order mention``: atoms in the order their objects are named (by name or a
    lexicon alias), unnamed objects last in scene order; ``sorted`` leaves targets as made."""
    scene = ["table", "rack", "red", "green", "blue", "yellow", "purple"]
    atoms = sorted(["on(green, red)", "on(yellow, blue)", "on(blue, purple)"])
    assert mention_order(atoms, "on(green, red); on(yellow, blue); on(blue, purple)", scene) == [
        "on(green, red)", "on(yellow, blue)", "on(blue, purple)"]
    tower = sorted(["on(blue, yellow)", "on(green, blue)", "on(red, green)"])
    assert mention_order(tower, "From the bottom up: yellow, blue, green, red.", scene) == [
        "on(blue, yellow)", "on(green, blue)", "on(red, green)"]
    every = ["handempty()", "on(blue, rack)", "on(green, rack)", "on(red, rack)"]
    assert mention_order(every, "Put every box on the shelf.", scene) == [
        "on(red, rack)", "on(green, rack)", "on(blue, rack)", "handempty()"]
    named = ["on(blue, rack)", "on(red, table)"]
    assert mention_order(named, "Leave the scarlet box and rack the navy one.", scene,
                         {"red": ["scarlet"], "blue": ["navy"]}) == ["on(red, table)", "on(blue, rack)"]
    assert mention_order(["on(b1, b10)", "on(b10, b2)"], "b10 goes on b2, then b1 on b10.", ["b1", "b2", "b10"]) == [
        "on(b10, b2)", "on(b1, b10)"]

    t = load_templates(TABLE)
    domain = tamp.load_domain(TABLE / "domain.pddl")
    problem = tamp.load_problem(TABLE / "problems" / "task3-three-to-rack.pddl", domain, seed=1000)
    fam = next(f for f in t.families if f.name == "three-named-to-rack")
    instance = instantiate(fam, problem, t.classes, random.Random(3))
    task_problem = with_goal(problem, instance, "test")
    plan = tamp.plan(task_problem, "bfs", seed=1000)
    made = examples_of(task_problem, plan, instance, "task3-three-to-rack", 1000)
    data = Dataset(made, [], DataStats(), "test")
    assert order_goal_targets(data, "sorted").train == made
    goals = order_goal_targets(data, "mention", t.lexicon.words()).train[0]
    words = instance.instruction.lower()
    listed = ast.literal_eval(goals.target[:-1])
    boxes = [a.split("(")[1].split(",")[0] for a in listed]  # on(box, rack): the named box first
    positions = [min((words.find(w.lower()) for w in [o, *t.lexicon.words().get(o, [])] if w.lower() in words),
                     default=len(words)) for o in boxes]
    assert len(listed) == 3 and positions == sorted(positions) and sorted(listed) == made[0].gold
    assert goals.prompt == made[0].prompt and order_goal_targets(data, "mention").train[1:] == made[1:]
