"""Training data without templates: sampled goals, generic phrasings, words from names."""

from __future__ import annotations

import dataclasses
from pathlib import Path

import tamp
from tamp.llm.train import sampled
from tamp.llm.train.phrasing import FAMILIES, FRAMES
from tamp.llm.train.rename import renamed_copy
from tamp.llm.planners.verbalise import Words, sibling_splits, split_words

COURIER = Path(__file__).parent / "data" / "courier"
ROOT = Path(__file__).resolve().parents[3]


def courier():
    domain = tamp.load_domain(COURIER / "domain.pddl")
    return tamp.load_problem(COURIER / "problems" / "two-rooms.pddl", domain)


def test_names_split_at_separators_digits_and_sibling_letters():
    assert split_words("at-robby") == ["at", "robby"]
    assert split_words("car1") == ["car", "1"]
    assert split_words("power_on") == ["power", "on"]
    assert split_words("isOpen") == ["is", "open"]
    assert sibling_splits(["rooma", "roomb", "parcel1"]) == {"rooma": "room a", "roomb": "room b", "parcel1": "parcel 1"}
    # a lone name ending in a letter is not split: nothing tells it apart from a sibling
    assert sibling_splits(["kitchen"]) == {"kitchen": "kitchen"}


def test_names_are_split_as_the_files_spell_them():
    """PDDL is case insensitive and the parser keeps names in lower case; their words come
    from the spelling the files wrote (``inTank``, ``triXRoll``), comments and strings aside."""
    domain = tamp.load_domain("""
    ; a comment saying InTank and TANKEMPTY is not a spelling
    (define (domain darkRoom) (:requirements :strips :typing)
      (:types film tank) (:predicates (inTank ?f - film ?t - tank) (tankEmpty ?t - tank))
      (:action loadTank :parameters (?f - film ?t - tank) :text "load {?f} into {?t}"
        :precondition (tankEmpty ?t) :effect (and (inTank ?f ?t) (not (tankEmpty ?t)))))""")
    problem = tamp.load_problem("""(define (problem p) (:domain darkRoom)
      (:objects triXRoll - film tankA tankB - tank) (:init (tankEmpty tankA) (tankEmpty tankB))
      (:goal (inTank triXRoll tankA)))""", domain)
    assert set(domain.predicates) == {"intank", "tankempty"}
    assert domain.written("intank") == "inTank" and problem.written("tankempty") == "tankEmpty"
    assert problem.written("trixroll") == "triXRoll" and problem.written("loadtank") == "loadTank"
    assert split_words("triXRoll") == ["tri", "x", "roll"]
    words = Words(problem)
    assert words.obj("trixroll") == "tri x roll" and words.obj("tanka") == "tank a"
    assert words.atom(("tankempty", "tankb")) == "tank b is empty"
    assert words.atom(("intank", "trixroll", "tanka")) == "tri x roll is in tank a"


def test_atoms_without_templates_read_from_their_names():
    words = Words(courier())
    assert words.atom(("robot-at", "roomb")) == "robot is at room b"
    assert words.atom(("parcel-at", "parcel1", "roomb")) == "parcel 1 is at room b"
    assert words.atom(("hand-free",)) == "hand free"
    assert words.atom(("holding", "parcel2")) == "parcel 2 holding"
    assert words.atom(("is-at", "roomb")) == "room b is at"
    assert words.step("grab", ("parcel1", "rooma")) == "grab parcel 1 room a"
    assert Words(courier(), split=False).atom(("parcel-at", "parcel1", "roomb")) == "parcel1 is at roomb"


def test_templates_are_used_where_the_domain_has_them():
    domain = tamp.load_domain(ROOT / "domains" / "blocks" / "domain.pddl")
    problem = tamp.load_problem(ROOT / "domains" / "blocks" / "problems" / "stack3.pddl", domain)
    words = Words(problem)
    assert words.atom(("on", "red", "green")) == "red is on top of green"
    assert words.step("pick", ("red",)) == "pick up red from the table"


def test_generation_is_deterministic_for_a_seed_and_differs_across_seeds():
    a = sampled.generate(COURIER, 12, 3, seed=4, log=None)
    b = sampled.generate(COURIER, 12, 3, seed=4, log=None)
    c = sampled.generate(COURIER, 12, 3, seed=5, log=None)
    assert [dataclasses.asdict(e) for e in a.train + a.heldout] == [dataclasses.asdict(e) for e in b.train + b.heldout]
    assert [e.instruction for e in a.train] != [e.instruction for e in c.train]


def test_sampled_goals_are_reachable_changes_labelled_by_bfs():
    data = sampled.generate(COURIER, 20, 5, seed=0, log=None)
    problem = courier()
    init = {(a.predicate, *a.args) for a in problem.init}
    goals = [e for e in data.train + data.heldout if e.kind == "goals"]
    assert goals and data.stats.instances == 20 and data.stats.heldout_instances == 5
    kinds = {e.kind for e in data.train}
    assert kinds == {"goals", "next", "plan"}
    for e in goals:
        assert e.gold and e.target.startswith("[") and e.target.endswith("]]")
        # never a goal that already holds: some gold literal is false at the start
        parsed = [tuple(a.replace("(", " ").replace(")", "").replace(",", " ").split()) for a in e.gold]
        assert not all((a[1:] not in init) if a[0] == "not" else (a in init) for a in parsed), e.instruction
    for e in data.train:
        if e.kind == "plan":  # the whole plan, ending in done(), as the planners score it
            assert e.target.endswith("'done()']")


def test_held_out_instances_use_only_held_out_frames():
    data = sampled.generate(COURIER, 5, 25, seed=1, log=None)
    trained = {f for family in FAMILIES for f in FRAMES[family][1]}
    held = {f for family in FAMILIES for f in FRAMES[family][2]}
    assert not trained & held
    for e in data.heldout:
        assert e.heldout and e.family in FAMILIES


def test_renamed_copies_keep_the_structure_with_fresh_names(tmp_path):
    copy = renamed_copy(COURIER, tmp_path / "copy", seed=3)
    text = (copy / "domain.pddl").read_text()
    for old in ("robot-at", "parcel-at", "holding", "walk", "grab"):
        assert old not in text
    domain = tamp.load_domain(copy / "domain.pddl")
    problem = tamp.load_problem(next((copy / "problems").glob("*.pddl")), domain)
    assert len(domain.skills) == 3 and len(domain.predicates) == 5 and len(problem.objects) == 4
    assert tamp.plan(problem, "bfs").solved and len(tamp.plan(problem, "bfs")) == 3


def test_bucketed_batches_cover_each_epoch_once_with_less_padding():
    import random

    from tamp.llm.train.train import TrainConfig, _next_batch

    rng = random.Random(0)
    encoded = [([0] * rng.randint(20, 600), []) for _ in range(8 * 16 * 2)]
    padded = {}
    for bucket in (False, True):
        config, order, seen, padded[bucket] = TrainConfig(batch=8, bucket=bucket), [], [], 0
        r = random.Random(1)
        for _ in range(32):  # one epoch
            batch, order = _next_batch(encoded, order, config, r)
            seen += [id(b) for b in batch]
            padded[bucket] += 8 * max(len(ids) for ids, _ in batch)
        assert sorted(seen) == sorted(id(e) for e in encoded)
    assert padded[True] < 0.75 * padded[False]


def test_rephrasings_and_step_wordings_that_leak_a_protected_instruction_are_dropped(tmp_path):
    import shutil

    from tamp.llm.train.leakage import find_leaks, protected_instructions

    shutil.copytree(COURIER, tmp_path / "courier")
    first = sampled.generate(tmp_path / "courier", 30, 0, seed=0, log=None, phrasings=2)
    said = sorted({e.instruction for e in first.train})[::2]  # half of what the data says becomes protected
    (tmp_path / "courier" / "eval").mkdir()
    rows = [f"x{i}\tprimitive\ttwo-rooms.pddl\t{t}\t(hand-free)" for i, t in enumerate(said)]
    (tmp_path / "courier" / "eval" / "instructions.tsv").write_text("id\tfamily\tscene\tinstruction\tgoal\n" + "\n".join(rows) + "\n")
    data = sampled.generate(tmp_path / "courier", 30, 0, seed=0, log=None, phrasings=2)
    names = {o.lower() for o in courier().all_objects()}
    assert data.stats.dropped_leak > 0
    assert find_leaks({e.instruction for e in data.train}, protected_instructions(tmp_path / "courier"), names) == []


def test_sampled_goals_ask_for_negations_and_say_them():
    """Atoms a walk made false are asked for as negative literals, said negated, written
    ``not p(a)`` in the targets and ``(not (p a))`` in the formal goal; most one-step goals
    are dropped, so the next-skill data does not teach stopping after the first step."""
    from tamp.llm.planners.verbalise import negated

    assert negated("lamp 1 is on") == "lamp 1 is not on"
    assert negated("the robot's hands are empty") == "the robot's hands are not empty"
    assert negated("hand free") == "it is not the case that hand free"
    assert Words(courier()).atom(("not", "parcel-at", "parcel1", "roomb")) == "parcel 1 is not at room b"
    data = sampled.generate(COURIER, 60, 0, seed=0, log=None)
    goals = [e for e in data.train if e.kind == "goals"]
    negative = [e for e in goals if any(a.startswith("not ") for a in e.gold)]
    assert negative and len(negative) < len(goals)
    assert any(" not " in e.instruction.lower() or "(not (" in e.instruction for e in negative)
    assert data.stats.dropped_trivial > 0
    firsts = [e for e in data.train if e.kind == "next" and e.prompt.endswith("sequence: [")]
    assert firsts and not any(e.target.startswith("'done()'") for e in firsts)
    lengths = [len(e.gold) for e in data.train if e.kind == "plan"]
    assert sum(n > 1 for n in lengths) > sum(n == 1 for n in lengths)


def test_goal_literals_read_a_conjunction_with_negations():
    from tamp.lang import parse_formula

    formula = parse_formula("(and (robot-at roomb) (not (hand-free)))")
    assert sampled.goal_literals(formula) == [("robot-at", "roomb"), ("not", "hand-free")]
    assert sampled.pddl_atom(("not", "parcel-at", "parcel1", "roomb")) == "(not (parcel-at parcel1 roomb))"
