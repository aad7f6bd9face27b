"""Structured decoding and option normalisation, with the real local model (SmolLM2-135M)."""

from __future__ import annotations

import math
from pathlib import Path

import pytest

import tamp
from tamp.llm.planners.common import Run
from tamp.llm.planners.decoding import (_best_literals, _chosen, _extensions, by_expected_success, decode_goal_sets,
                                        option_values, predict_goal_sets)
from tamp.llm.planners.decoding import holds as goal_holds
from tamp.llm.planners.parsing import is_negative, positive
from tamp.lang import parse_formula
from tamp.search.statespace import reachable_states

ROOT = Path(__file__).resolve().parents[3]
TABLEENV = ROOT / "domains" / "tableenv"
BLOCKS = ROOT / "domains" / "blocks"


def load(folder: Path, name: str, seed: int = 0):
    return tamp.load_problem(folder / "problems" / name, tamp.load_domain(folder / "domain.pddl"), seed=seed)


@pytest.fixture(scope="module")
def model():
    from tamp.llm.backends.factory import make_backend

    return make_backend("local", dtype="float32", adapter="none")


def _python_bfs(task) -> set[int]:
    """Every reachable state by a plain set-based search: the oracle for the vectorised one."""
    seen, frontier = {task.init}, [task.init]
    while frontier:
        nxt = []
        for state in frontier:
            for _, succ in task.successors(state):
                if succ not in seen:
                    seen.add(succ)
                    nxt.append(succ)
        frontier = nxt
    return seen


@pytest.mark.parametrize("folder,name", [(BLOCKS, "stack4.pddl"), (TABLEENV, "task2-table-then-under.pddl")])
def test_reachable_states_match_a_plain_search(folder, name):
    task = tamp.ground(load(folder, name))
    space = reachable_states(task)
    oracle = _python_bfs(task)
    assert space is not None and len(space) == len(oracle)
    for fact in range(task.num_facts):  # a fact is satisfiable iff some oracle state holds it
        assert space.satisfiable([fact]) == any(s >> fact & 1 for s in oracle)
    assert space.count([]) == len(oracle)
    assert reachable_states(task, max_states=len(oracle) - 1) is None


def test_impossible_pairs_are_unsatisfiable():
    task = tamp.ground(load(TABLEENV, "task1-all-on-rack.pddl"))
    space = reachable_states(task)
    index = task.fact_index
    assert not space.satisfiable([index[("on", "red", "rack")], index[("on", "red", "table")]])
    assert not space.satisfiable([index[("inhand", "red")], index[("handempty",)]])
    assert space.satisfiable([index[("on", "red", "rack")], index[("on", "blue", "rack")]])


def test_pmi_is_the_log_probability_ratio(model):
    from tamp.llm.planners.session import LLMAccount

    account = LLMAccount(model)
    prompt, null = "Put the red box on the rack.\nGoal: ", "\nGoal: "
    options = ["on(red, rack)", "on(blue, table)", "done"]
    given = model.score(prompt, options).scores
    base = model.score(null, options).scores
    pmi = option_values(account, prompt, options, "pmi", null)
    mean = option_values(account, prompt, options, "mean")
    total = option_values(account, prompt, options, "sum")
    for i in range(len(options)):
        assert pmi[i] == pytest.approx(given[i].logprob - base[i].logprob, abs=1e-4)
        assert mean[i] == pytest.approx(given[i].mean_logprob, abs=1e-4)
        assert total[i] == pytest.approx(given[i].logprob, abs=1e-4)
    assert pmi[0] > pmi[1]  # the instruction raises the atom it names


@pytest.mark.parametrize("normalize", ["mean", "sum", "pmi"])
def test_decoded_goal_sets_are_well_formed_and_consistent(model, normalize):
    problem = load(TABLEENV, "task5-two-to-rack.pddl")
    run = Run(problem, "test", model, 0, None)
    decoded = predict_goal_sets(run, normalize=normalize, beam=2, top=3, max_atoms=3)
    task = run.symbolic.task
    space = reachable_states(task)
    assert decoded.sets and decoded.calls >= 2
    now = set(run.root().relations(problem, run.symbolic))
    holds = [goal_holds(g, frozenset(), now) for g in decoded.sets]
    assert holds == sorted(holds)  # sets that already hold come last
    ranked = by_expected_success(decoded.sets, decoded.scores)[0]  # within each group: by expected success
    assert [i for i in ranked if not holds[i]] + [i for i in ranked if holds[i]] == list(range(len(holds)))
    for goal in decoded.sets:
        assert 1 <= len(goal) <= 3
        assert all(positive(atom) in task.fact_index for atom in goal)  # only grounded facts, or their negation
        wanted = [task.fact_index[a] for a in goal if not is_negative(a)]
        assert space.holding(wanted, [task.fact_index[positive(a)] for a in goal if is_negative(a)]).any()
        for atom in goal:  # what the prompt shows parses back to the same atom
            assert run.vocab.parse_atom(run.vocab.atom_surface(atom)) == atom
    assert run.llm.used.rejected == 0


def test_decoding_follows_the_model_and_respects_consistency(model):
    """With a vocabulary of two contradictory atoms, the model's favourite comes first and
    the other can never join it."""
    from tamp.llm.planners.session import LLMAccount

    atoms = [("on", "red", "rack"), ("on", "red", "table")]
    prompt = "The red box must end on the rack. Goal predicate set: ["
    decoded = decode_goal_sets(LLMAccount(model), prompt, None, atoms, lambda a: f"{a[0]}({', '.join(a[1:])})",
                               normalize="sum", beam=2, top=2, consistent=lambda s: len(s) < 2)  # fmt: skip
    assert all(len(s) == 1 for s in decoded.sets)
    values = option_values(LLMAccount(model), prompt + "[", ["'on(red, rack)']]", "'on(red, table)']]"], "sum")
    best = atoms[0] if values[0] >= values[1] else atoms[1]
    assert decoded.sets[0] == frozenset([best])
    assert all(math.isfinite(s) for s in decoded.scores)
    assert decoded.scores[0] == pytest.approx(max(values), abs=1e-4)  # a one-atom set: its closing option's score


def test_options_end_on_token_boundaries_of_the_whole_answer(model):
    """An atom option ends with the comma or the brackets after it: the full answer's
    log-probability is then exactly the sum of the options' (a quote-ending option would
    end in a token that the whole answer never has)."""
    from tamp.llm.planners.session import LLMAccount

    account = LLMAccount(model)
    prompt = "Goal predicate set: ["
    whole = option_values(account, prompt, ["['on(blue, rack)', 'on(red, rack)']]"], "sum")[0]
    first = option_values(account, prompt, ["['on(blue, rack)',"], "sum")[0]
    second = option_values(account, prompt + "['on(blue, rack)',", [" 'on(red, rack)']]"], "sum")[0]
    assert first + second == pytest.approx(whole, abs=1e-3)


def test_the_shortlist_keeps_the_best_literals_and_those_meeting_each_request():
    a, b, c, d = [("p", x) for x in "abcd"]
    values = [-1.0, -5.0, -9.0, -math.inf, -2.0, -4.0, -8.0, -math.inf]  # closing a..d, then leaving open a..d
    assert _best_literals(values, [a, b, c, d], 2) == {a, b}
    assert _best_literals(values, [a, b, c, d], 2, demands=[frozenset({c, d})]) == {a, b, c}  # d has no value
    assert _extensions((a,), [a, b, c, d], None, frozenset(), shortlist=frozenset({a, b})) == [b]
    assert _extensions((a,), [a, b, c, d], None, frozenset({d}), shortlist=frozenset({a, b})) == [b, d]  # required


def test_a_shortlist_as_long_as_the_vocabulary_decodes_as_scoring_every_literal(model):
    problem = load(TABLEENV, "task5-two-to-rack.pddl")
    run = Run(problem, "test", model, 0, None)
    prompt, null = run.prompt_pair("goals", run.root(), "pmi")
    from tamp.llm.planners.decoding import literals

    vocabulary = literals(run.symbolic.task)
    decode = lambda n: decode_goal_sets(run.llm, prompt, null, vocabulary, run.vocab.atom_surface, normalize="pmi",  # noqa: E731
                                        max_atoms=3, shortlist=n)  # fmt: skip
    every, long, short = decode(0), decode(len(vocabulary)), decode(1)
    assert (long.sets, long.scores) == (every.sets, every.scores)
    assert all(len(s) <= 2 for s in short.sets)  # after the first atom only its parent's best literal is offered
    assert every.sets


def test_expected_success_ranks_a_set_above_the_sets_it_contains():
    from tamp.llm.planners.decoding import by_expected_success, undominated

    a, b, c = frozenset({"x"}), frozenset({"x", "y"}), frozenset({"z"})
    scores = [math.log(0.5), math.log(0.4), math.log(0.1)]  # a likely, b = a + y, c unrelated
    order, values = by_expected_success([a, b, c], scores)
    assert order == [1, 0, 2]  # b reaches a too, at the risk of y: 0.4 + 0.5 * 0.5 > 0.5 > 0.1
    assert values == pytest.approx([0.5, 0.65, 0.1])
    ranked = [[a, b, c][i] for i in order]
    assert undominated(ranked) == [b, c]  # a, inside the better-ranked b, no longer ends a search early
    # unrelated sets keep the score order; an infinite score has no mass
    order, values = by_expected_success([c, a], [math.log(0.3), math.log(0.7)])
    assert order == [1, 0]
    assert by_expected_success([a, c], [0.0, -math.inf]) == ([0, 1], [1.0, 0.0])
    assert by_expected_success([], []) == ([], [])


def test_a_long_shot_superset_does_not_outrank_the_set_it_contains():
    """"Pick up the red box.": {inhand(red)} with 99% of the mass, the same plus two rack
    atoms with 1% (an adapter measured so, 2026-12-21). Without a risk per unasked atom the
    1% set came first; with it, only a superset with at least ``risk`` times the mass does."""
    from tamp.llm.planners.decoding import SUPERSET_RISK, by_expected_success

    hold = frozenset({("inhand", "red")})
    more = hold | {("on", "blue", "rack"), ("on", "green", "rack")}
    one_more = hold | {("on", "blue", "rack")}
    assert by_expected_success([hold, more], [math.log(0.99), math.log(0.01)], risk=0.0)[0] == [1, 0]
    order, values = by_expected_success([hold, more], [math.log(0.99), math.log(0.01)])
    assert order == [0, 1] and values == pytest.approx([0.99, 0.01 + 0.99 * (1 - SUPERSET_RISK) ** 2])
    # one unasked atom: the superset wins exactly when its mass exceeds risk x the subset's
    for mass, first in ((0.3, one_more), (0.2, hold)):
        order, _ = by_expected_success([hold, one_more], [math.log(1 - mass), math.log(mass)], risk=0.3)
        assert [hold, one_more][order[0]] == first


def test_sets_that_already_hold_come_after_those_that_need_a_change():
    from tamp.llm.planners.decoding import GoalDecoding, changes_first

    now = {("on", "red", "table"), ("on", "blue", "table")}
    held, change, partly = frozenset(now), frozenset({("on", "red", "rack")}), frozenset({("on", "red", "table"), ("inhand", "blue")})
    decoded = changes_first(GoalDecoding([held, change, partly], [-1.0, -2.0, -3.0], 5, [0.5, 0.3, 0.2]), now)
    assert decoded.sets == [change, partly, held] and decoded.scores == [-2.0, -3.0, -1.0]
    assert decoded.values == [0.3, 0.2, 0.5] and decoded.calls == 5
    only_held = changes_first(GoalDecoding([held, frozenset({("on", "red", "table")})], [-1.0, -2.0], 1, []), now)
    assert only_held.sets[0] == held  # every set holds: the instruction may ask for what is already so


def test_a_set_that_leaves_a_named_object_out_pays_the_miss_cost(model):
    """Closing a set costs ``miss_cost`` per named object none of its atoms mentions: the
    finished sets' scores differ by exactly that, and a high cost leaves only covering sets."""
    from tamp.llm.planners.session import LLMAccount

    atoms = [("on", "red", "rack"), ("on", "blue", "rack"), ("on", "green", "rack")]
    surface = lambda a: f"{a[0]}({', '.join(a[1:])})"  # noqa: E731
    prompt = "Put the red box on the rack, and the blue one too. Goal predicate set: ["
    named = frozenset({"red", "blue"})
    plain = decode_goal_sets(LLMAccount(model), prompt, None, atoms, surface, beam=2, top=3)
    costly = decode_goal_sets(LLMAccount(model), prompt, None, atoms, surface, beam=2, top=3, named=named, miss_cost=1.5)
    both = dict(zip(plain.sets, plain.scores))
    shared = [s for s in costly.sets if s in both]
    assert shared
    for s, score in zip(costly.sets, costly.scores):
        if s in both:
            missing = len(named - {o for a in s for o in a[1:]})
            assert score == pytest.approx(both[s] - 1.5 * missing, abs=1e-4)
    forced = decode_goal_sets(LLMAccount(model), prompt, None, atoms, surface, beam=2, top=3, named=named, miss_cost=50.0)
    assert forced.sets and all(named <= {o for a in s for o in a[1:]} for s in forced.sets)


def test_a_hypothesis_whose_best_options_all_close_short_of_a_request_also_goes_on():
    """Its best ``beam`` options, and, when each closes a set leaving a request unmet, the best
    option going on with a literal that meets one ("print it on all three sheets")."""
    a, b, c = [("p", x) for x in "abc"]
    values = [-1.0, -2.0, -3.0, -4.0, -6.0, -5.0]  # closing a, b, c; then going on with a, b, c
    assert _chosen(values, (), [a, b, c], 2) == [0, 1]  # no requests: the best two
    assert _chosen(values, (), [a, b, c], 2, demands=[frozenset({a})]) == [0, 1]  # closing with a meets it
    assert _chosen(values, (), [a, b, c], 2, demands=[frozenset({a}), frozenset({c})]) == [0, 1, 5]  # on with c
    assert _chosen([-1.0, -2.0, -3.0, -4.0], (b,), [a, c], 1, demands=[frozenset({b})]) == [0]  # b: in the set
    open_first = [-3.0, -2.0, -3.0, -1.0, -6.0, -5.0]
    assert _chosen(open_first, (), [a, b, c], 2, demands=[frozenset({c})]) == [3, 1]  # one goes on already


def test_a_set_that_leaves_a_request_unmet_pays_the_cover_cost(model):
    """Closing a set costs ``cover_cost`` per demand (a request's literals) none of its atoms
    is: the finished sets' scores differ by exactly that, and a high cost leaves only sets
    that meet every demand."""
    from tamp.llm.planners.session import LLMAccount

    atoms = [("on", "red", "rack"), ("on", "blue", "rack"), ("on", "green", "rack")]
    surface = lambda a: f"{a[0]}({', '.join(a[1:])})"  # noqa: E731
    prompt = "Put the red box on the rack, and the blue one too. Goal predicate set: ["
    demands = [frozenset({atoms[0]}), frozenset({atoms[1], atoms[2]})]
    plain = decode_goal_sets(LLMAccount(model), prompt, None, atoms, surface, beam=2, top=3)
    costly = decode_goal_sets(LLMAccount(model), prompt, None, atoms, surface, beam=2, top=3, demands=demands,
                              cover_cost=1.5)  # fmt: skip
    both = dict(zip(plain.sets, plain.scores))
    assert [s for s in costly.sets if s in both]
    for s, score in zip(costly.sets, costly.scores):
        if s in both:
            assert score == pytest.approx(both[s] - 1.5 * sum(1 for d in demands if not d & s), abs=1e-4)
    forced = decode_goal_sets(LLMAccount(model), prompt, None, atoms, surface, beam=2, top=3, demands=demands,
                              cover_cost=50.0)  # fmt: skip
    assert forced.sets and all(d & forced.sets[0] for d in demands)


def test_each_atom_of_a_set_adds_its_prior_to_the_score(model):
    """``prior``: every atom a set holds adds its prior to the set's score, so a set's score
    moves by exactly the sum of its atoms' priors, and a large cost keeps an atom out."""
    from tamp.llm.planners.session import LLMAccount

    atoms = [("on", "red", "rack"), ("on", "blue", "rack"), ("on", "green", "rack")]
    surface = lambda a: f"{a[0]}({', '.join(a[1:])})"  # noqa: E731
    prompt = "Put the red box on the rack. Goal predicate set: ["
    prior = {atoms[0]: -0.5, atoms[1]: -2.0, atoms[2]: 0.0}
    base = decode_goal_sets(LLMAccount(model), prompt, None, atoms, surface, beam=3, top=3)
    plain = dict(zip(base.sets, base.scores))
    moved = decode_goal_sets(LLMAccount(model), prompt, None, atoms, surface, beam=3, top=3, prior=prior)
    shared = [s for s in moved.sets if s in plain]
    assert shared
    for s, score in zip(moved.sets, moved.scores):
        if s in plain:
            assert score == pytest.approx(plain[s] + sum(prior[a] for a in s), abs=1e-4)
    barred = decode_goal_sets(LLMAccount(model), prompt, None, atoms, surface, beam=3, top=3,
                              prior={**prior, atoms[0]: -100.0})  # fmt: skip
    assert barred.sets and all(atoms[0] not in s for s in barred.sets[:1])


def test_written_out_atoms_are_in_every_decoded_set_and_negated_ones_in_none(model):
    """Lexically constrained decoding: the model alone decodes sets without on(blue, rack) or
    with on(green, rack); with the one required and the other forbidden, every set has the
    one and none the other, and an impossible requirement is dropped rather than leaving no set."""
    from tamp.llm.planners.session import LLMAccount

    atoms = [("on", "red", "rack"), ("on", "blue", "rack"), ("on", "green", "rack"), ("on", "blue", "table")]
    surface = lambda a: f"{a[0]}({', '.join(a[1:])})"  # noqa: E731
    prompt = "Put the red box on the rack. Goal predicate set: ["
    plain = decode_goal_sets(LLMAccount(model), prompt, None, atoms, surface, beam=2, top=3)
    need, avoid = frozenset({("on", "blue", "rack")}), frozenset({("on", "green", "rack")})
    assert any(not need <= s or avoid & s for s in plain.sets)
    bound = decode_goal_sets(LLMAccount(model), prompt, None, atoms, surface, beam=2, top=3, required=need,
                             forbidden=avoid)  # fmt: skip
    assert bound.sets and all(need <= s and not (avoid & s) for s in bound.sets)
    blue_twice = lambda chosen: not {("on", "blue", "rack"), ("on", "blue", "table")} <= set(chosen)  # noqa: E731
    clash = frozenset({("on", "blue", "rack"), ("on", "blue", "table")})
    dropped = decode_goal_sets(LLMAccount(model), prompt, None, atoms, surface, beam=2, top=3, required=clash,
                               consistent=blue_twice)  # fmt: skip
    assert dropped.sets == plain.sets
    unknown = decode_goal_sets(LLMAccount(model), prompt, None, atoms, surface, beam=2, top=3,
                               required=frozenset({("on", "purple", "rack")}), consistent=blue_twice)  # fmt: skip
    assert unknown.sets == plain.sets  # an atom outside the vocabulary is no constraint
    many = decode_goal_sets(LLMAccount(model), prompt, None, atoms, surface, beam=2, top=3, max_atoms=1,
                            required=frozenset(atoms[:3]))  # fmt: skip
    assert many.sets and all(set(atoms[:3]) <= s for s in many.sets)  # max_atoms grows to what is written out


def test_a_counted_set_closes_only_once_it_mentions_that_many_objects(model):
    """For "Put the red box on the rack." the model closes sets with fewer than three boxes; with
    a count of three boxes every set names three, and a count no set can meet is dropped."""
    from tamp.llm.planners.session import LLMAccount

    boxes = ("red", "green", "blue")
    atoms = [("on", b, "rack") for b in boxes] + [("on", b, "table") for b in boxes]
    surface = lambda a: f"{a[0]}({', '.join(a[1:])})"  # noqa: E731
    prompt = "Put the red box on the rack. Goal predicate set: ["
    plain = decode_goal_sets(LLMAccount(model), prompt, None, atoms, surface, beam=2, top=3)
    count = ((frozenset(boxes), 3),)
    assert any(len({a[1] for a in s}) < 3 for s in plain.sets)
    counted = decode_goal_sets(LLMAccount(model), prompt, None, atoms, surface, beam=2, top=3, at_least=count)
    assert counted.sets and all(len({a[1] for a in s}) >= 3 for s in counted.sets)
    one_each = lambda chosen: len({a[1] for a in chosen}) == len(chosen)  # noqa: E731  # a box is in one place
    never = decode_goal_sets(LLMAccount(model), prompt, None, atoms[:2], surface, beam=2, top=3, at_least=count,
                             consistent=one_each)  # fmt: skip
    assert never.sets == decode_goal_sets(LLMAccount(model), prompt, None, atoms[:2], surface, beam=2, top=3,
                                          consistent=one_each).sets  # fmt: skip


def test_an_atom_written_after_not_is_kept_false_by_the_planners_goal():
    """The forbidden atoms are part of the decoded goal: llmp plans to the set *and* their
    negation (goal_formula), and a set that holds only while one of them does is not held."""
    from tamp.llm.planners.decoding import goal_formula, holds

    red, green = ("on", "red", "rack"), ("on", "green", "rack")
    assert str(goal_formula(frozenset({green}), frozenset({red}))) == str(
        parse_formula("(and (on green rack) (not (on red rack)))"))  # fmt: skip
    assert holds(frozenset({green}), frozenset(), {green, red})
    assert not holds(frozenset({green}), frozenset({red}), {green, red})
    assert holds(frozenset({green}), frozenset({red}), {green, ("on", "red", "table")})


def test_negative_literals_are_decodable_held_and_planned_as_negations():
    """Goal sets may ask for an atom to be false: the vocabulary holds the negation of every
    fact that holds initially and a skill can delete, and holds/goal_formula read them."""
    from tamp.llm.planners.decoding import goal_formula, literals

    problem = load(TABLEENV, "task5-two-to-rack.pddl")
    task = tamp.ground(problem)
    vocabulary = literals(task)
    deleted = {task.facts[i] for op in task.ops for i in op.delete if task.init >> i & 1}
    negatives = [positive(a) for a in vocabulary if is_negative(a)]
    assert negatives and set(negatives) == deleted and len(vocabulary) == len(task.facts) + len(deleted)
    atom = sorted(deleted)[0]
    goal = frozenset({("not", *atom)})
    assert goal_holds(goal, frozenset(), set()) and not goal_holds(goal, frozenset(), {atom})
    assert str(goal_formula(goal | {("on", "red", "rack")})) == f"(and (on red rack) (not ({' '.join(atom)})))"
