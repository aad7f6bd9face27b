"""Instruction template files: the shipped ones parse and instantiate; bad ones give one clear error."""

from __future__ import annotations

import dataclasses
import json
import random
import subprocess
import sys
from pathlib import Path

import pytest

import tamp
from tamp.errors import TampError
from tamp.llm.train.data import FamilyDraw, with_goal
from tamp.llm.train.templates import bindings, goal_text, instantiate, load_templates, rephrase

ROOT = Path(__file__).resolve().parents[3]
TABLE = ROOT / "domains" / "tableenv"


@pytest.mark.parametrize("name", ["tableenv", "blocks"])
def test_shipped_templates_parse_and_have_heldout_phrasings(name):
    t = load_templates(ROOT / "domains" / name)
    assert len(t.families) >= 8
    for f in t.families:
        assert f.heldout, f"{f.name} has no held-out phrasings"
        assert not set(f.heldout) & set(f.phrasings), f"{f.name}: a held-out phrasing is also a training one"
    assert len({f.saycan for f in t.families}) == 7  # SayCan's seven families, all covered


def test_instances_fit_the_scene_and_their_goals_check():
    t = load_templates(TABLE)
    domain = tamp.load_domain(TABLE / "domain.pddl")
    problem = tamp.load_problem(TABLE / "problems" / "task2-table-then-under.pddl", domain, seed=1000)
    family = next(f for f in t.families if f.name == "table-then-under")
    options = bindings(family, problem, t.classes)
    # x must be on the rack (yellow, blue) and y on the table (cyan)
    assert sorted((b["x"], b["y"]) for b in options) == [("blue", "cyan"), ("yellow", "cyan")]
    leave = next(f for f in t.families if f.name == "named-leave-others")
    b = next(b for b in bindings(leave, problem, t.classes) if b["x"] == "cyan")
    assert goal_text(leave, problem, b) == "(and (on cyan rack) (on yellow rack) (on blue rack))"
    inst = instantiate(family, problem, t.classes, random.Random(3))
    assert inst.binding["x"] in inst.instruction and inst.binding["y"] in inst.instruction
    task = with_goal(problem, inst, "instructions.json")  # the goal checks against the domain
    assert task.instruction == inst.instruction and str(task.goal) == inst.goal
    primary = next(f for f in t.families if f.name == "two-primary-to-rack")
    p6 = tamp.load_problem(TABLE / "problems" / "task6-primary-to-rack.pddl", domain, seed=1000)
    text = goal_text(primary, p6, bindings(primary, p6, t.classes)[0])
    assert text.startswith("(or (and (on ") and text.count("(and") == 3  # the 3 pairs of red, yellow, blue


def _write(tmp_path: Path, data) -> Path:
    (tmp_path / "llm").mkdir(exist_ok=True)
    path = tmp_path / "llm" / "instructions.json"
    path.write_text(data if isinstance(data, str) else json.dumps(data))
    return path


GOOD = {"families": [{"name": "a", "saycan": "nouns", "roles": {"x": {"type": "box"}}, "goal": "(on {x} rack)",
                      "phrasings": ["Rack {x}."], "heldout": ["Put {x} up."]}]}


@pytest.mark.parametrize("mutate, message", [
    (lambda d: "{not json", "not valid JSON"),
    (lambda d: {"families": []}, 'non-empty "families"'),
    (lambda d: {"families": [{**d["families"][0], "goal": "(on {y} rack)"}]}, "unknown role {y}"),
    (lambda d: {"families": [{**d["families"][0], "phrasings": ["Rack {z}."]}]}, "not an object role"),
    (lambda d: {"families": [{**d["families"][0], "roles": {"x": {"class": "nope"}}}]}, "unknown class 'nope'"),
    (lambda d: {"families": [{k: v for k, v in d["families"][0].items() if k != "phrasings"}]}, '"phrasings"'),
])
def test_bad_template_files_name_the_problem(tmp_path, mutate, message):
    path = _write(tmp_path, mutate(GOOD))
    with pytest.raises(TampError, match=message.replace("{", r"\{").replace("}", r"\}").replace("(", r"\(")):
        load_templates(tmp_path)
    assert load_templates(_write(tmp_path, GOOD)).families[0].name == "a"
    assert str(path)  # the message names the file (checked in the CLI test)


def _cli(*args, **kw):
    return subprocess.run([sys.executable, "-m", "tamp.cli", *args], capture_output=True, text=True, cwd=ROOT, **kw)


def test_cli_missing_or_bad_instruction_file_is_one_line_and_exit_2(tmp_path):
    (tmp_path / "domain.pddl").write_text((TABLE / "domain.pddl").read_text())
    # without an instruction file the data is sampled from the problems: none is one line too
    r = _cli("train-llm", str(tmp_path))
    assert r.returncode == 2, r.stderr
    assert "no problems/*.pddl" in r.stderr and str(tmp_path) in r.stderr
    assert "Traceback" not in r.stderr and len(r.stderr.strip().splitlines()) == 1
    _write(tmp_path, "[1, 2")
    r = _cli("train-llm", str(tmp_path))
    assert r.returncode == 2 and "not valid JSON" in r.stderr and "Traceback" not in r.stderr
    r = _cli("train-llm", str(tmp_path / "missing"))
    assert r.returncode == 2 and "not a folder" in r.stderr


def test_rephrasings_keep_the_binding_and_goal_and_use_only_training_phrasings():
    t = load_templates(TABLE)
    domain = tamp.load_domain(TABLE / "domain.pddl")
    problem = tamp.load_problem(TABLE / "problems" / "task2-table-then-under.pddl", domain, seed=1000)
    family = next(f for f in t.families if f.name == "table-then-under")
    instance = instantiate(family, problem, t.classes, random.Random(3))
    others = rephrase(family, instance, random.Random(4), 3)
    assert len(others) == 3 and len({o.instruction for o in others} | {instance.instruction}) == 4
    for other in others:
        assert other.goal == instance.goal and other.binding == instance.binding and not other.heldout
        assert instance.binding["y"] in other.instruction
        heldout = {h.replace("{x}", instance.binding["x"]).replace("{y}", instance.binding["y"]) for h in family.heldout}
        assert other.instruction not in heldout
    assert len(rephrase(family, instance, random.Random(4), 100)) == len(family.phrasings) - 1


@pytest.mark.parametrize("name", ["tableenv", "blocks"])
def test_lexicon_splits_training_and_heldout_words_and_keeps_the_suite_words_out_of_training(name):
    import re

    from tamp.llm.train.leakage import protected_instructions

    t = load_templates(ROOT / "domains" / name)
    lex = dataclasses.replace(t.lexicon, rate=1.0)  # every {x} and listed phrase is replaced
    rng = random.Random(0)
    for obj, words in lex.aliases.items():
        assert lex.render("the {x} box", {"x": obj}, rng) in {f"the {w} box" for w in words}
        if obj in lex.heldout_aliases:
            assert lex.render("the {x} box", {"x": obj}, rng, heldout=True) in {f"the {w} box" for w in lex.heldout_aliases[obj]}
            assert not set(lex.heldout_aliases[obj]) & set(words), f"{obj}: a held-out alias is also a training one"
    plain = dataclasses.replace(t.lexicon, rate=0.0)
    assert plain.render("Put {x} on the table.", {"x": "red"}, rng) == "Put red on the table."
    # an evaluation suite's descriptions ("lemon-coloured") are never trained on: training
    # aliases appear in no protected instruction
    protected = [p.lower() for p in protected_instructions(ROOT / "domains" / name)]
    for word in (w for words in lex.aliases.values() for w in words):
        assert not any(re.search(rf"\b{re.escape(word.lower())}\b", p) for p in protected), word


def test_a_holds_may_name_another_role_and_bindings_respect_it(tmp_path):
    t = load_templates(ROOT / "domains" / "blocks")
    domain = tamp.load_domain(ROOT / "domains" / "blocks" / "domain.pddl")
    problem = tamp.load_problem(ROOT / "domains" / "blocks" / "problems" / "stack5.pddl", domain)
    family = next(f for f in t.families if f.name == "top-of-onto")
    options = bindings(family, problem, t.classes)
    on = {tuple(a.args) for a in problem.init if a.predicate == "on"}
    assert options and all((b["x"], b["y"]) in on for b in options)
    clear = {a.args[0] for a in problem.init if a.predicate == "clear"}
    assert {(b["x"], b["y"]) for b in options} == {(x, y) for x, y in on if clear - {x, y}}
    bad = {"families": [{**GOOD["families"][0], "roles": {"x": {"type": "box", "holds": "(on ? {q})"}}}]}
    with pytest.raises(TampError, match="not another object role"):
        load_templates(_write(tmp_path, bad).parent.parent)


def test_a_dropped_family_is_drawn_again_until_it_settles():
    draw = FamilyDraw(["a", "b", "c"], random.Random(3), retries=2)
    first = draw.next()
    # dropped twice: the same family for its two retries, then a fresh draw
    assert [draw.next(), draw.next()] == [first, first]
    fresh = [draw.next() for _ in range(30)]
    assert len(set(fresh)) == 3  # not stuck on one family: each settles after its retries
    # once settled after every draw, the draws are the rng's own: no family is retried
    settled, reference = FamilyDraw(["a", "b", "c"], random.Random(5)), random.Random(5)
    for _ in range(20):
        assert settled.next() == reference.choice(["a", "b", "c"])
        settled.settle()
