"""The training strings are exactly the strings the LLM planners score (the prompt contract).

A planner run (:class:`tamp.llmplan.common.Run`) is stepped through the verified BFS plan;
its prompts, built from its own relationships and executed skills, must equal the examples'.
"""

from __future__ import annotations

import random
from pathlib import Path

import pytest

import tamp
from tamp.llm.local import LocalModel
from tamp.llmplan import prompts
from tamp.llmplan.common import Run
from tamp.llmtrain.data import examples_of, with_goal
from tamp.llmtrain.templates import instantiate, load_templates

ROOT = Path(__file__).resolve().parents[2]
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
    fs = prompts.FewShot(header=run.fewshot.header, examples=[])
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
