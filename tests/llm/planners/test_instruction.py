"""What an instruction says outright (tamp.llm.planners.instruction): written-out and infix atoms,
counts, listed objects. No model needed."""

from __future__ import annotations

from pathlib import Path

import tamp
from tamp.llm.planners.instruction import counted_objects, listed_subjects, named_subjects, read_constraints, written_atoms

ROOT = Path(__file__).resolve().parents[3]
TABLEENV = ROOT / "domains" / "tableenv"
BLOCKS = ROOT / "domains" / "blocks"


def load(folder: Path, name: str, seed: int = 0):
    return tamp.load_problem(folder / "problems" / name, tamp.load_domain(folder / "domain.pddl"), seed=seed)


def test_named_subjects_are_the_things_the_instruction_names():
    facts = tamp.ground(load(TABLEENV, "task1-all-on-rack.pddl")).facts
    text = "Put the Red and the blue box on the rack, then push the green one under it with the hook."
    assert named_subjects(text, facts) == {"red", "blue", "green", "hook"}  # the rack is where, not what
    assert named_subjects("Put the royal-blue box and the pale ice-blue one away.", facts) == frozenset()
    assert named_subjects("Pick up the box that is not on the rack.", facts) == frozenset()


def test_written_atoms_are_the_ground_fluents_the_instruction_spells_out():
    facts = tamp.ground(load(TABLEENV, "task1-all-on-rack.pddl")).facts
    assert written_atoms("on(green, rack) and not on(red, rack)", facts) == (
        {("on", "green", "rack")}, {("on", "red", "rack")})  # fmt: skip
    assert written_atoms("Goal: INHAND(blue); under( green ,rack ).", facts) == (
        {("inhand", "blue"), ("under", "green", "rack")}, frozenset())  # fmt: skip
    # a variable, an unknown predicate or object, and a parenthesis in prose are not atoms
    for text in ("for every box b: on(b, rack)", "above(red, rack)", "on(purple, rack)",
                 "Put the red box on the rack (the one on the left)."):  # fmt: skip
        assert written_atoms(text, facts) == (frozenset(), frozenset()), text


def test_atoms_written_in_pddl_are_read_with_their_negations():
    facts = tamp.ground(load(TABLEENV, "task1-all-on-rack.pddl")).facts
    assert written_atoms("(on green rack) (not (on red rack))", facts) == (
        {("on", "green", "rack")}, {("on", "red", "rack")})  # fmt: skip
    assert written_atoms("Goal: (and (INHAND blue) (not (under green rack)))", facts) == (
        {("inhand", "blue")}, {("under", "green", "rack")})  # fmt: skip
    for text in ("(on purple rack)", "(on ?b rack)", "Put it there (on the left)."):
        assert written_atoms(text, facts) == (frozenset(), frozenset()), text


def test_a_predicate_written_between_two_object_names_is_a_written_atom():
    facts = tamp.ground(load(BLOCKS, "tower5.pddl")).facts  # red, green, blue, yellow, cyan
    # a chain writes every link; "the" may come before the second name
    assert written_atoms("Build two stacks: green on red, and cyan on yellow on the blue.", facts) == (
        {("on", "green", "red"), ("on", "cyan", "yellow"), ("on", "yellow", "blue")}, frozenset())  # fmt: skip
    # a negation word before it in its clause asks against it; the next clause is free again
    assert written_atoms("Never put green on red, but red on green.", facts) == (
        {("on", "red", "green")}, {("on", "green", "red")})  # fmt: skip
    assert written_atoms("Red on blue, without putting cyan on blue.", facts) == (
        {("on", "red", "blue")}, {("on", "cyan", "blue")})  # fmt: skip
    # a noun between the names, punctuation, a hyphenated or unknown name, a unary predicate: no atom
    for text in ("Put the green block on the red block.", "green, on red", "blue-green on red", "purple on red",
                 "ontable red", "green on top of red"):  # fmt: skip
        assert written_atoms(text, facts) == (frozenset(), frozenset()), text
    facts = tamp.ground(load(TABLEENV, "task1-all-on-rack.pddl")).facts
    assert written_atoms("Get blue on the rack and never put red on the rack; green under the rack.", facts) == (
        {("on", "blue", "rack"), ("under", "green", "rack")}, {("on", "red", "rack")})  # fmt: skip
    assert written_atoms("Put the red box on the rack.", facts) == (frozenset(), frozenset())


def test_the_objects_an_instruction_lists_with_and_are_the_subjects_a_set_must_mention():
    facts = tamp.ground(load(TABLEENV, "task1-all-on-rack.pddl")).facts  # red, green, blue; the hook
    assert listed_subjects("Put the red and the blue box on the rack and push the green box under it.", facts) == {
        "red", "blue"}  # fmt: skip
    assert listed_subjects("Put the red, green and blue boxes on the rack.", facts) == {"red", "green", "blue"}
    assert listed_subjects("Red, green and the hook go on the table.", facts) == {"red", "green", "hook"}
    # "or", a single name, the places (the rack and the table are no fact's first argument), a
    # negated clause, a hyphenated word: no list
    for text in ("Put the red or the blue box on the rack.", "Put the red box on the rack and the table.",
                 "Do not move the red and the blue box.", "Put the blue-green and red boxes away."):  # fmt: skip
        assert listed_subjects(text, facts) == frozenset(), text


def test_a_count_on_a_type_is_a_lower_bound_on_the_objects_a_set_mentions():
    blocks = load(BLOCKS, "tower6.pddl")  # six blocks
    six = frozenset(blocks.objects_of_type("block"))
    for text, n in (("Stack all six blocks in one column.", 6), ("Pile the other four blocks on the blue one.", 4),
                    ("Build a four-block tower.", 4), ("Build a pair of two-block stacks.", 2)):  # fmt: skip
        assert counted_objects(text, blocks) == ((six, n),), text
    # a partitive, a negated clause, more than there are, one, and a description of the scene count nothing
    for text in ("Put one of the three blocks on the table.", "Do not move two blocks.", "Stack seven blocks.",
                 "Pick up one block.", "Two blocks are too far away; stack one on the other."):  # fmt: skip
        assert counted_objects(text, blocks) == (), text
    boxes = load(TABLEENV, "task6-primary-to-rack.pddl")
    assert counted_objects("Put all five boxes on the rack.", boxes) == ((frozenset(boxes.objects_of_type("box")), 5),)
    assert counted_objects("Put two hooks on the rack.", boxes) == ()  # one hook


def test_read_constraints_gathers_written_atoms_counts_and_listed_objects():
    problem = load(TABLEENV, "task1-all-on-rack.pddl")
    facts = tamp.ground(problem).facts
    said = read_constraints("Put the red and the blue box on the rack, and never put green under the rack.", problem,
                            facts)  # fmt: skip
    assert said.required == frozenset() and said.forbidden == {("under", "green", "rack")}
    assert said.at_least == ((frozenset({"blue"}), 1), (frozenset({"red"}), 1))
    said = read_constraints("Put all three boxes on the rack.", problem, facts)
    assert said.at_least == ((frozenset(problem.objects_of_type("box")), 3),) and not said.required


def test_objects_said_in_words_are_read_as_their_names():
    from tamp.llm.planners.instruction import written_names

    objects = ["rooma", "roomb", "parcel1", "parcel2", "loc-x1-y0", "red", "cutting-board"]
    text = "Take parcel 1 and Parcel 2 to room b, then loc x 1 y 0; put red on the cutting board."
    assert written_names(text, objects) == "Take parcel1 and parcel2 to roomb, then loc-x1-y0; put red on the cutting-board."
    assert written_names("Put red on the rack.", ["red", "rack"]) == "Put red on the rack."


def test_false_before_or_after_an_atom_asks_against_it():
    facts = tamp.ground(load(TABLEENV, "task1-all-on-rack.pddl")).facts
    assert written_atoms("Make true: (on green rack). Make false: (on red rack).", facts) == (
        {("on", "green", "rack")}, {("on", "red", "rack")})  # fmt: skip
    assert written_atoms("on(blue, rack) is false, on(red, rack) true", facts) == (
        {("on", "red", "rack")}, {("on", "blue", "rack")})  # fmt: skip
    # "false" in an earlier sentence, or after the next atom, leaves an atom asked for
    assert written_atoms("Nothing is false. (on red rack) and (on blue rack) false", facts) == (
        {("on", "red", "rack")}, {("on", "blue", "rack")})  # fmt: skip


NULLARY = """(define (domain yard)
  (:types wagon place)
  (:predicates (wagon_at ?w - wagon ?p - place) (loco_free) (ready))
  (:action park :parameters (?w - wagon ?p - place) :precondition (ready)
    :effect (and (wagon_at ?w ?p) (loco_free))))
"""


def test_an_instruction_of_written_atoms_only_is_exactly_its_goal(tmp_path):
    (tmp_path / "domain.pddl").write_text(NULLARY)
    (tmp_path / "p.pddl").write_text("(define (problem p) (:domain yard) (:objects w1 w2 - wagon depot - place)"
                                     " (:init (ready)) (:goal (loco_free)))")  # fmt: skip
    problem = tamp.load_problem(tmp_path / "p.pddl", tamp.load_domain(tmp_path / "domain.pddl"))
    facts = tamp.ground(problem).facts
    said = read_constraints("wagon_at(w1, depot) and loco_free - make these hold.", problem, facts)
    assert said.required == {("wagon_at", "w1", "depot"), ("loco_free",)} and said.exact
    said = read_constraints("wagon_at w2 depot; loco_free", problem, facts)  # bare, as a user may write them
    assert said.required == {("wagon_at", "w2", "depot"), ("loco_free",)} and said.exact
    # a word that only contains the name, or a plain word, is no nullary atom
    assert read_constraints("Is the loco_freed? Get ready.", problem, facts) == read_constraints("", problem, facts)
    # an object named outside the atoms: the instruction asks for more than it writes out
    said = read_constraints("(wagon_at w1 depot), then park w2 too", problem, facts)
    assert said.required == {("wagon_at", "w1", "depot")} and not said.exact
    assert not read_constraints("Park w1 at the depot.", problem, facts).exact
