"""Parsing LLM output into skills and goal atoms: accepted forms, rejections with reasons, no crash."""

from pathlib import Path

import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

import tamp
from tamp.llm.planners import DONE, Rejection, Vocabulary, split_items, split_sets
from tamp.llm.planners.prompts import build, load_fewshot, next_options
from tamp.llm.planners.state import Symbolic
from tamp.plan import Step

ROOT = Path(__file__).resolve().parents[3]
TABLEENV = ROOT / "domains" / "tableenv"
BLOCKS = ROOT / "domains" / "blocks"


@pytest.fixture(scope="module")
def task1():
    domain = tamp.load_domain(TABLEENV / "domain.pddl")
    return tamp.load_problem(TABLEENV / "problems" / "task1-all-on-rack.pddl", domain, seed=0)


@pytest.fixture(scope="module")
def vocab(task1):
    return Vocabulary(task1)


@pytest.fixture(scope="module")
def blocks():
    domain = tamp.load_domain(BLOCKS / "domain.pddl")
    return tamp.load_problem(BLOCKS / "problems" / "stack3.pddl", domain)


def kinds(parsed):
    return [r.kind for r in parsed.rejections]


@pytest.mark.parametrize(
    "text",
    [
        '["pick(red)", "place(red, rack)"]',
        "['pick(red)', 'place(red, rack)']",
        "Sure! Here is the plan: ['PICK(Red)', 'place( red ,rack )'] Hope it helps.",
        "pick(red)\nplace(red, rack)",
        "1. pick(red)\n2. place(red, rack)",
        "[pick(red), place(red, rack)]",
        "[(pick red), (place red rack)]",
        "['pick(red)', 'place(red, rack)'",  # cut at max_tokens
    ],
)
def test_skill_list_forms(vocab, text):
    parsed = vocab.parse_skill_list(text)
    assert parsed.items == [Step("pick", ("red",)), Step("place", ("red", "rack"))]
    assert parsed.rejections == []


@pytest.mark.parametrize(
    "text, kind",
    [
        ("fly(red)", "unknown-skill"),
        ("pick(purple)", "unknown-object"),
        ("pick(red, blue)", "wrong-arity"),
        ("place(red)", "wrong-arity"),
        ("place(red, hook)", "wrong-type"),  # hook is not a surface
        ("pull(hook, red)", "wrong-type"),
        ("pick red now please", "malformed"),
        ("", "malformed"),
        ("(()", "malformed"),
    ],
)
def test_skill_rejections(vocab, text, kind):
    result = vocab.parse_skill(text)
    assert isinstance(result, Rejection)
    assert result.kind == kind and result.reason


def test_done_and_mixed_list(vocab):
    parsed = vocab.parse_skill_list("['pick(red)', 'fly(red)', 'pick(foo)', 'done()']")
    assert parsed.items == [Step("pick", ("red",)), Step(DONE)]
    assert kinds(parsed) == ["unknown-skill", "unknown-object"]


def test_templates_give_the_surface_syntax(blocks):
    vocab = Vocabulary(blocks)
    parsed = vocab.parse_skill_list('["Pick up red from the table", "stack red on top of  green", "take blue off red"]')
    assert parsed.items == [Step("pick", ("red",)), Step("stack", ("red", "green")), Step("unstack", ("blue", "red"))]
    assert vocab.surface("stack", ("red", "green")) == "stack red on top of green"
    atoms = vocab.parse_goal_sets("[['red is on top of green', 'on(green, blue)']]")
    assert atoms.items == [frozenset({("on", "red", "green"), ("on", "green", "blue")})]


def test_goal_sets(vocab):
    parsed = vocab.parse_goal_sets("[['on(red, rack)', 'on(blue, rack)'], ['on(green, rack)'], ['glow(red)'], ['on(red, hook)']]")
    assert parsed.items == [frozenset({("on", "red", "rack"), ("on", "blue", "rack")}), frozenset({("on", "green", "rack")})]
    assert kinds(parsed) == ["unknown-predicate", "wrong-type"]
    flat = vocab.parse_goal_sets("['on(red, rack)', 'red is on rack', 'handempty()']")
    assert flat.items == [frozenset({("on", "red", "rack"), ("handempty",)})]
    assert kinds(vocab.parse_goal_sets("nothing here")) == ["malformed"]


def test_precondition_rejection(task1, vocab):
    symbolic = Symbolic(task1)
    state = symbolic.init
    place = vocab.parse_skill("place(red, rack)")
    rejected = symbolic.apply(state, place)
    assert isinstance(rejected, Rejection) and rejected.kind == "precondition"
    state = symbolic.apply(state, vocab.parse_skill("pick(red)"))
    assert isinstance(state, int)
    assert isinstance(symbolic.apply(state, vocab.parse_skill("pick(blue)")), Rejection)  # the hand is full
    assert Step("place", ("red", "rack")) in symbolic.applicable(state)


def test_prompt_format(task1):
    fewshot = load_fewshot(task1)
    assert fewshot.examples and fewshot.source.endswith("tableenv/llm/fewshot.json")
    prompt = build(fewshot, "plan", ["table", "rack", "red"], ["on(red, table)"], "Put the red box on the rack.",
                   goals=[["on(red, rack)"]], executed=["pick(red)"])  # fmt: skip
    assert "Available scene objects: ['table', 'rack', 'red']" in prompt
    assert "Object relationships: ['on(red, table)']" in prompt
    assert prompt.endswith("Goal predicate set: [['on(red, rack)']]\nRobot action sequence: ['pick(red)'")
    assert next_options(["pick(red)"], ["place(red, rack)"]) == [", 'place(red, rack)'", ", 'done()'"]
    assert build(fewshot, "goals", [], [], "x").endswith("Goal predicate set: [")


_SYMBOLIC = {}


def _symbolic(problem):
    if id(problem) not in _SYMBOLIC:
        _SYMBOLIC[id(problem)] = Symbolic(problem)
    return _SYMBOLIC[id(problem)]


ANYTHING = st.one_of(
    st.text(max_size=300),
    st.text(alphabet="[](),'\" \npickplaceredrackhookdone{}?", max_size=200),
    st.lists(st.sampled_from(["pick", "place", "(", ")", "[", "]", ",", "'", "red", "rack", "hook", " ", "\n", "done"]),
             max_size=60).map("".join),  # fmt: skip
)


@settings(max_examples=300, deadline=None, suppress_health_check=[HealthCheck.function_scoped_fixture])
@given(text=ANYTHING)
def test_nothing_an_llm_says_crashes(task1, vocab, text):
    split_items(text)
    split_sets(text)
    for parsed in (vocab.parse_skill_list(text), vocab.parse_goal_sets(text)):
        for r in parsed.rejections:
            assert r.kind and isinstance(r.reason, str)
    symbolic = _symbolic(task1)
    state = symbolic.init
    for item in vocab.parse_skill_list(text).items:  # what the planners do with a proposal
        assert isinstance(item, Step)
        assert item.skill == DONE or item.skill in vocab.skills
        nxt = symbolic.apply(state, item)
        assert isinstance(nxt, (int, Rejection))
        state = nxt if isinstance(nxt, int) else state
    for goal in vocab.parse_goal_sets(text).items:
        assert all(atom[0] in vocab.predicates for atom in goal)
    result = vocab.parse_skill(text)
    assert isinstance(result, (Step, Rejection))


def test_negative_literals_are_written_and_read_back(vocab):
    from tamp.llm.planners.parsing import negative

    literal = negative(("on", "red", "rack"))
    assert vocab.atom_surface(literal) == "not on(red, rack)"
    for text in ("not on(red, rack)", "(not (on red rack))", "NOT  on(red,rack)"):
        assert vocab.parse_atom(text) == literal, text
    assert isinstance(vocab.parse_atom("not on(purple, rack)"), Rejection)
    assert vocab.parse_atom("on(red, rack)") == ("on", "red", "rack")
