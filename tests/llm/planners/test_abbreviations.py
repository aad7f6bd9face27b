"""Abbreviated IPC-style names (tamp.llm.planners.abbreviations) as the lexical grounding reads
them: "room B" is ``rm-b``, "printed" says ``prtd``, "both reports" means ``rpt1`` and
``rpt2``. A small domain written for this test (its printing skill is ``run-off``, so only
the abbreviation says ``prtd``); no model needed."""

from __future__ import annotations

import tamp
from tamp.llm.planners.abbreviations import abbreviated, abbreviates, spelled_out
from tamp.llm.planners.decoding import literals
from tamp.llm.planners.grounding import Grounding

DOMAIN = """
(define (domain copyroom)
  (:requirements :strips :typing)
  (:types doc prt loc)
  (:predicates (qd ?d - doc) (prtd ?d - doc) (in ?d - doc ?p - prt) (at ?d - doc ?l - loc) (bnd ?d - doc) (bdr ?l - loc))
  (:action run-off :parameters (?d - doc ?p - prt)
    :precondition (qd ?d) :effect (and (prtd ?d) (in ?d ?p) (not (qd ?d))))
  (:action take :parameters (?d - doc ?p - prt ?l - loc)
    :precondition (in ?d ?p) :effect (and (at ?d ?l) (not (in ?d ?p))))
  (:action move :parameters (?d - doc ?a - loc ?b - loc)
    :precondition (at ?d ?a) :effect (and (at ?d ?b) (not (at ?d ?a))))
  (:action bind :parameters (?d - doc ?l - loc) :precondition (and (at ?d ?l) (bdr ?l)) :effect (bnd ?d)))
"""
PROBLEM = """
(define (problem copies) (:domain copyroom)
  (:instruction "-")
  (:objects rpt1 rpt2 bk1 - doc p1 - prt dsk rm-a rm-b bnd-st - loc)
  (:init (qd rpt1) (qd rpt2) (qd bk1) (bdr bnd-st))
  (:goal (prtd rpt1)))
"""


def grounding(instruction: str) -> tuple[Grounding, list]:
    problem = tamp.load_problem(PROBLEM, tamp.load_domain(DOMAIN))
    task = tamp.ground(problem)
    return Grounding(problem, task, instruction), literals(task)


def test_what_reads_as_an_abbreviation():
    assert abbreviated("rpt") and abbreviated("prtd") and abbreviated("rm")
    assert not abbreviated("desk") and not abbreviated("dry") and not abbreviated("a4")  # y is a vowel
    assert abbreviates("rpt", "report") and abbreviates("dsk", "desk") and abbreviates("bk", "booklet")
    assert abbreviates("prtd", "printed") and abbreviates("prtd", "print")  # the d of a past tense
    assert not abbreviates("prtd", "printer")  # the word must end where the part's stem does
    assert abbreviates("crd", "card") and not abbreviates("crd", "cleared")  # c then the next consonant
    assert not abbreviates("rm", "rm") and not abbreviates("rm", "rearrangement")  # at most 4 times as long


def test_names_said_in_words_are_written_as_names():
    objects = ["rm-a", "rm-b", "rpt1", "dsk", "p1"]
    assert spelled_out("Take report 1 to room B.", objects) == "Take rpt1 to rm-b."
    assert spelled_out("Leave it on the desk", objects) == "Leave it on the dsk"
    assert spelled_out("remove a page", objects) == "remove a page"  # one letter must be a capital
    assert spelled_out("room  -  A", objects) == "rm-a"


def test_a_word_names_the_one_object_whose_abbreviated_name_it_spells_out():
    g, _ = grounding("Bind the booklet.")
    assert "bk1" in g.named


def test_a_plural_means_the_objects_sharing_an_abbreviated_part():
    g, vocabulary = grounding("Print both reports.")
    demands = g.demands(vocabulary)
    assert any(("prtd", "rpt1") in d for d in demands) and any(("prtd", "rpt2") in d for d in demands)
    assert not any(("prtd", "bk1") in d for d in demands)


def test_words_say_abbreviated_predicates():
    g, vocabulary = grounding("Get the booklet printed.")
    assert max(vocabulary, key=g.prior) == ("prtd", "bk1") and g.said_fraction(("prtd", "bk1")) == 1.0
    g, vocabulary = grounding("Move report 2 to room A.")
    assert max(vocabulary, key=g.prior) == ("at", "rpt2", "rm-a")
