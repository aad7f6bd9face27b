"""Lexical grounding (tamp.llm.planners.grounding): which goal literals an instruction's own words
point at, read from the domain's names and templates. No model needed."""

from __future__ import annotations

import tamp
from tamp.llm.planners.decoding import literals
from tamp.llm.planners.grounding import Grounding, stem

# a small domain written for this test: no :text on the predicates, templates on two skills
DOMAIN = """
(define (domain workshop)
  (:requirements :strips :typing)
  (:types bench tool heater)
  (:predicates (robot-at ?b - bench) (tool-on ?t - tool ?b - bench) (holding ?t - tool)
               (sharpened ?t - tool) (heater-running ?h - heater) (heater-near ?h - heater ?b - bench)
               (has-vice ?b - bench))
  (:action walk :parameters (?from - bench ?to - bench)
    :precondition (robot-at ?from) :effect (and (robot-at ?to) (not (robot-at ?from))))
  (:skill grab :parameters (?t - tool ?b - bench) :text "pick up {?t} from {?b}"
    :precondition (and (robot-at ?b) (tool-on ?t ?b)) :effect (and (holding ?t) (not (tool-on ?t ?b))))
  (:skill lay-down :parameters (?t - tool ?b - bench) :text "put {?t} down on {?b}"
    :precondition (and (robot-at ?b) (holding ?t)) :effect (and (tool-on ?t ?b) (not (holding ?t))))
  (:action sharpen :parameters (?t - tool ?b - bench)
    :precondition (and (robot-at ?b) (has-vice ?b) (holding ?t)) :effect (sharpened ?t))
  (:action start-heater :parameters (?h - heater ?b - bench)
    :precondition (and (robot-at ?b) (heater-near ?h ?b)) :effect (heater-running ?h))
  (:action stop-heater :parameters (?h - heater ?b - bench)
    :precondition (and (robot-at ?b) (heater-near ?h ?b) (heater-running ?h)) :effect (not (heater-running ?h))))
"""
PROBLEM = """
(define (problem shop) (:domain workshop)
  (:instruction "-")
  (:objects north south - bench chisel1 chisel2 saw - tool h1 h2 - heater)
  (:init (robot-at north) (tool-on chisel1 north) (tool-on chisel2 south) (tool-on saw north)
         (heater-near h1 north) (heater-near h2 south) (heater-running h2) (has-vice south))
  (:goal (holding saw)))
"""


def grounding(instruction: str) -> tuple[Grounding, list]:
    problem = tamp.load_problem(PROBLEM, tamp.load_domain(DOMAIN))
    task = tamp.ground(problem)
    return Grounding(problem, task, instruction), literals(task)


def best(instruction: str) -> tuple:
    g, vocabulary = grounding(instruction)
    return max(vocabulary, key=g.prior)


def test_stems_join_inflections():
    assert stem("chopped") == stem("chop") == "chop"
    assert stem("dried") == stem("dry") == "dry"
    assert stem("served") == stem("serve")
    assert stem("sharpened") == stem("sharpen")
    assert stem("glass") == "glass" and stem("boxes") == "box"


def test_a_skill_verb_points_at_its_effect_on_the_named_object():
    # "pick up" is grab's template; chisel1 is named, so chisel2 and the saw pay as its siblings
    assert best("Pick up chisel1.") == ("holding", "chisel1")
    g, _ = grounding("Pick up chisel1.")
    assert g.prior(("holding", "chisel1")) == 0.0
    assert g.prior(("holding", "chisel2")) < g.prior(("holding", "chisel1"))
    # the predicate's own name, inflected
    assert best("Sharpen chisel2.") == ("sharpened", "chisel2")


def test_a_negation_is_said_by_the_skill_that_makes_a_fact_false():
    g, vocabulary = grounding("Stop h2.")
    assert ("not", "heater-running", "h2") in vocabulary
    assert best("Stop h2.") == ("not", "heater-running", "h2")
    assert g.prior(("not", "heater-running", "h2")) > g.prior(("heater-running", "h1"))


def test_unchanging_facts_describe_and_relate_objects():
    # "the bench with the vice" is south (has-vice); "the heater by north" is h1 (heater-near)
    assert best("Walk to the bench with the vice.") == ("robot-at", "south")
    assert best("Start the heater near north.") == ("heater-running", "h1")


def test_what_already_holds_pays():
    g, _ = grounding("Put the saw down.")
    # tool-on(saw, north) holds initially: the instruction asks for a change
    assert g.prior(("tool-on", "saw", "north")) == g.prior(("tool-on", "saw", "south")) - g.weight


def test_type_words_and_object_names_are_not_relation_words():
    g, _ = grounding("Hand me the saw.")
    assert "saw" not in g.said and "tool" not in {w for ws in g._sources[("holding", "saw")] for w in ws}


def test_each_request_demands_the_literals_that_meet_it():
    """A request (a part at punctuation, "and", "then") demands the literals that say its
    words about the objects it names; a part naming only objects takes the verb before it."""
    g, vocabulary = grounding("Sharpen chisel1 and chisel2, then put the saw down on south.")
    demands = g.demands(vocabulary)
    assert frozenset({("sharpened", "chisel1")}) in demands
    assert frozenset({("sharpened", "chisel2")}) in demands
    assert any(("tool-on", "saw", "south") in d for d in demands)
    assert all(("heater-running", "h1") not in d for d in demands)


def test_a_word_only_one_object_name_has_names_that_object():
    """"the shed" names ``south-shed`` when no other object's name says "shed"; a word that
    is also a relation or skill word of the domain ("grab") names nothing, and the word is no
    relation word itself."""
    problem_text = PROBLEM.replace("north south - bench", "north-bay south-shed grab-rack - bench").replace(
        "north)", "north-bay)").replace("south)", "south-shed)").replace("north ", "north-bay ").replace("south ", "south-shed ")
    problem = tamp.load_problem(problem_text, tamp.load_domain(DOMAIN))
    task = tamp.ground(problem)
    g = Grounding(problem, task, "Put the saw down in the shed.")
    assert g._parts["shed"] == "south-shed" and "grab" not in g._parts and "bay" in g._parts
    named, words = g._read("put the saw down in the shed")
    assert named == {"saw", "south-shed"} and "shed" not in words
    demands = g.demands(literals(task))
    assert any(("tool-on", "saw", "south-shed") in d for d in demands)


def test_a_quantified_request_demands_its_literal_of_each_object_of_the_type():
    """"every tool" asks it of each tool, one demand each; an object for which it holds
    already (h2 runs) demands nothing; without a quantifier the request is one demand."""
    g, vocabulary = grounding("Sharpen every tool, then start all heaters.")
    demands = g.demands(vocabulary)
    for tool in ("chisel1", "chisel2", "saw"):
        assert frozenset({("sharpened", tool)}) in demands
    assert frozenset({("heater-running", "h1")}) in demands
    assert not any(("heater-running", "h2") in d for d in demands)
    g, vocabulary = grounding("Sharpen a tool.")
    one_of = [frozenset({("sharpened", t) for t in ("chisel1", "chisel2", "saw")})]
    assert g.demands(vocabulary) == one_of
    # a restriction after the type ("every tool that ...") or a description ("both are") keeps it one request
    for text in ("Sharpen every tool that is blunt.", "Sharpen all tools except one."):
        g, vocabulary = grounding(text)
        assert g.demands(vocabulary) == one_of, text
    g, vocabulary = grounding("Sharpen chisel1; nothing else needs sharpening.")
    assert g.demands(vocabulary) == [frozenset({("sharpened", "chisel1")})]


def test_a_request_denied_of_everything_demands_each_fact_undone():
    """"nothing on north" asks for every tool now on north to be off it: one demand per
    fact; "no tool" says the type, so the facts about tools are the ones denied."""
    for text in ("Nothing should be on north at the end.", "Leave no tool on north."):
        g, vocabulary = grounding(text)
        assert sorted(g.demands(vocabulary)) == [frozenset({("not", "tool-on", "chisel1", "north")}),
                                                 frozenset({("not", "tool-on", "saw", "north")})], text  # fmt: skip


def test_an_object_is_named_by_where_it_is_when_only_it_is_there():
    """"the tool from south": chisel2 is the one tool on south; north holds two tools, so
    "the tool on north" names neither. A type word of several objects is no name part."""
    g, vocabulary = grounding("Sharpen the tool from south.")
    assert g._read("sharpen the tool from south")[0] == {"south", "chisel2"}
    assert g.demands(vocabulary) == [frozenset({("sharpened", "chisel2")})]
    g, _ = grounding("Sharpen the tool on north.")
    assert g._read("sharpen the tool on north")[0] == {"north"}
    assert "tool" not in g._parts


def test_names_joined_by_underscores_are_read_whole():
    problem_text = PROBLEM.replace("chisel1", "chisel_1").replace("chisel2", "chisel_2")
    problem = tamp.load_problem(problem_text, tamp.load_domain(DOMAIN))
    task = tamp.ground(problem)
    g = Grounding(problem, task, "Sharpen chisel_2.")
    assert g.demands(literals(task)) == [frozenset({("sharpened", "chisel_2")})]


def test_an_object_is_described_by_what_holds_of_it_now():
    """A relative phrase ("the heater that is running", "the tool that's on south"), its
    denial ("the heater that isn't running") or a word before a kind ("the running heater")
    names the objects an initial fact picks, even of a predicate skills change."""
    g, vocabulary = grounding("Stop the heater that is running.")
    assert g._read("stop the heater that is running")[0] == {"h2"}
    assert best("Stop the heater that is running.") == ("not", "heater-running", "h2")
    g, _ = grounding("Start the heater that isn't running.")
    assert g._read("start the heater that isn't running")[0] == {"h1"}
    g, _ = grounding("Stop the running heater.")
    assert g._read("stop the running heater")[0] == {"h2"}
    g, _ = grounding("Pick up the tool that's on south.")
    assert g._read("pick up the tool that's on south")[0] == {"south", "chisel2"}
    g, _ = grounding("Start a heater.")  # no description: nothing named
    assert g._read("start a heater")[0] == set()


def test_a_pronoun_is_about_what_was_named_before_it():
    """"it": the last part naming anything; "them": every object named before, each its own
    request when quantified ("sharpen them both")."""
    g, vocabulary = grounding("Pick up chisel2 and sharpen it.")
    assert frozenset({("sharpened", "chisel2")}) in g.demands(vocabulary)
    g, vocabulary = grounding("Pick up chisel1, then the saw, and sharpen them both.")
    demands = g.demands(vocabulary)
    assert frozenset({("sharpened", "chisel1")}) in demands and frozenset({("sharpened", "saw")}) in demands
    g, vocabulary = grounding("Pick up chisel2 and sharpen a tool.")  # no pronoun: any tool
    assert frozenset({("sharpened", t) for t in ("chisel1", "chisel2", "saw")}) in g.demands(vocabulary)


def test_a_list_before_a_relation_asks_it_of_each():
    """"Put chisel1 and the saw down on south": both on south, one request each."""
    g, vocabulary = grounding("Put chisel1 and the saw down on south.")
    assert g.demands(vocabulary) == [frozenset({("tool-on", t, "south")}) for t in ("chisel1", "saw")]
    g, vocabulary = grounding("Pick up chisel1 and sharpen chisel2.")  # a verb of its own: no sharing
    assert frozenset({("sharpened", "chisel1")}) not in g.demands(vocabulary)


def test_a_quantifier_counts_and_a_place_restricts_which_objects():
    """"all three tools": each tool; "both tools from north": the two on north now, less
    where they start."""
    g, vocabulary = grounding("Sharpen all three tools.")
    assert g.demands(vocabulary) == [frozenset({("sharpened", t)}) for t in ("chisel1", "chisel2", "saw")]
    g, vocabulary = grounding("Pick up both tools from north.")
    assert g.demands(vocabulary) == [frozenset({("not", "tool-on", t, "north")}) for t in ("chisel1", "saw")]


def test_a_word_made_with_un_denies_the_relation():
    sharp = PROBLEM.replace("(has-vice south)", "(has-vice south) (sharpened chisel1) (sharpened chisel2)")
    problem = tamp.load_problem(sharp, tamp.load_domain(DOMAIN))
    g = Grounding(problem, tamp.ground(problem), "Pick up the tool that's still unsharpened.")
    assert g._read("pick up the tool that's still unsharpened")[0] == {"saw"}


def test_camel_case_names_say_their_words():
    """``heaterRunning`` says "heater" and "running" though the parser keeps ``heaterrunning``."""
    def camel(text: str) -> str:
        return text.replace("heater-running", "heaterRunning").replace("tool-on", "toolOn")

    problem = tamp.load_problem(camel(PROBLEM), tamp.load_domain(camel(DOMAIN)))
    task = tamp.ground(problem)
    g = Grounding(problem, task, "Stop the heater that is running.")
    assert g._read("stop the heater that is running")[0] == {"h2"}
    assert max(literals(task), key=g.prior) == ("not", "heaterrunning", "h2")
