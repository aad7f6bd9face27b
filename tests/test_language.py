"""The language: real IPC files, tamp's extensions, case, CRLF, Python-built models."""

from __future__ import annotations

import pytest

import tamp
from tamp.model import And, Atom, Forall, Literal, Not, Parameter, When
from conftest import DATA, ROOT, ipc_problems


@pytest.mark.parametrize("name,domain,problem", ipc_problems(), ids=[p[0] for p in ipc_problems()])
def test_every_ipc_file_parses(shared, name, domain, problem):
    d = tamp.load_domain(domain)
    p = tamp.load_problem(problem, d)
    assert p.domain is d
    assert p.init and p.goal.parts


def test_ipc_folder_is_complete(shared):
    assert len(ipc_problems()) == 26


def test_depot_types_are_case_insensitive_with_three_levels(shared):
    d = tamp.load_domain(shared / "depot" / "domain.pddl")
    assert d.is_subtype("crate", "surface") and d.is_subtype("crate", "locatable") and d.is_subtype("crate", "object")
    assert not d.is_subtype("truck", "surface")
    p = tamp.load_problem(shared / "depot" / "instance-1.pddl", d)
    assert p.objects["depot0"] == "depot" and p.objects["truck1"] == "truck"
    assert "drive" in d.skills  # declared as "Drive"


def test_upper_case_keywords_and_names(shared):
    d = tamp.load_domain(shared / "blocks" / "domain.pddl")
    p = tamp.load_problem(shared / "blocks" / "probBLOCKS-8-0.pddl", d)  # :INIT, AND, ON
    assert Atom("on", ("a", "g")) in p.init
    assert set(p.objects) == set("hgfecbda")


def test_crlf_tabs_and_comments():
    text = "; a comment\r\n(define (domain D) ; trailing\r\n\t(:predicates (P ?x))\r\n" \
           "\t(:action A :parameters (?x) :precondition (P ?x) :effect (not (P ?x))))\r\n"
    d = tamp.load_domain(text)
    assert d.name == "d" and list(d.skills) == ["a"] and list(d.predicates) == ["p"]
    assert isinstance(d.skills["a"].effect, Literal) and d.skills["a"].effect.negated


def test_crlf_error_positions():
    text = "(define (domain d)\r\n  (:predicates (p ?x))\r\n  (:action a :parameters (?x) :precondition (q ?x)))\r\n"
    with pytest.raises(tamp.TampError) as info:
        tamp.load_domain(text)
    assert (info.value.line, info.value.column) == (3, 46)  # the undefined predicate's name, after '('


def test_repeated_variable_names_in_predicate_declarations():
    # logistics declares (in ?obj ?obj)
    d = tamp.load_domain("(define (domain logistics) (:predicates (in ?obj ?obj) (at ?obj ?loc)))")
    assert d.predicates["in"].arity == 2


def test_skill_keyword_text_templates_and_instruction():
    d = tamp.load_domain(ROOT / "domains" / "blocks" / "domain.pddl")
    assert d.skills["pick"].text == "pick up {?a} from the table"
    assert d.predicates["on"].text == "{?a} is on top of {?b}"
    p = tamp.load_problem(ROOT / "domains" / "blocks" / "problems" / "stack3.pddl", d)
    assert p.instruction.startswith("Stack the red block")


def test_adl_constructs_parse():
    d = tamp.load_domain(DATA / "adl" / "briefcase.pddl")
    move = d.skills["move"]
    assert isinstance(move.precondition, And)
    forall = move.effect.parts[2]
    assert isinstance(forall.body, When)
    assert d.constants == {"bag": "object"}
    p = tamp.load_problem(DATA / "adl" / "briefcase-p1.pddl", d)
    assert isinstance(p.goal.parts[0], Forall)
    assert isinstance(p.goal.parts[1], Not)


def test_round_trip_through_writer(shared):
    for path in [shared / "depot" / "domain.pddl", DATA / "adl" / "briefcase.pddl", ROOT / "domains/blocks/domain.pddl"]:
        d = tamp.load_domain(path)
        again = tamp.load_domain(d.to_pddl())
        assert again.skills == d.skills and again.predicates == d.predicates and again.types == d.types
    d = tamp.load_domain(shared / "depot" / "domain.pddl")
    p = tamp.load_problem(shared / "depot" / "instance-2.pddl", d)
    q = tamp.load_problem(p.to_pddl(), d)
    assert q.init == p.init and q.goal == p.goal and q.objects == p.objects


def test_domain_built_in_python_plans_and_is_checked():
    d = tamp.Domain(
        "switches",
        requirements=(":strips", ":typing"),
        types={"object": None, "switch": "object"},
        predicates={"on": tamp.Predicate("on", (Parameter("?s", "switch"),), text="{?s} is on")},
        skills={
            "flip": tamp.Skill(
                "flip",
                (Parameter("?s", "switch"),),
                precondition=tamp.parse_formula("(not (on ?s))"),
                effect=tamp.parse_effect("(on ?s)"),
                text="flip {?s}",
            )
        },
    )
    tamp.check_domain(d)
    p = tamp.Problem("two", d, objects={"a": "switch", "b": "switch"}, goal=tamp.parse_formula("(and (on a) (on b))"))
    tamp.check_problem(p)
    plan = tamp.plan(p)
    assert [str(s) for s in plan.steps] == ["(flip a)", "(flip b)"]
    bad = tamp.Skill("flip2", (Parameter("?s", "switch"),), effect=tamp.parse_effect("(on ?t)"))
    d.skills["flip2"] = bad
    with pytest.raises(tamp.TampError, match="unbound variable"):
        tamp.check_domain(d)


def test_python_problem_with_wrong_object_type_is_rejected():
    d = tamp.load_domain(ROOT / "domains" / "blocks" / "domain.pddl")
    p = tamp.Problem("p", d, objects={"a": "block"}, init=[Atom("on", ("a", "zz"))])
    with pytest.raises(tamp.TampError, match="undefined object zz"):
        tamp.check_problem(p)
