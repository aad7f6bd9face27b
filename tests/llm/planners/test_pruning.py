"""The text2motion search's pruning (tamp.llm.planners.pruning) and the state space's distances it
rests on: exact checks on real scenes, no model."""

from __future__ import annotations

import collections
from pathlib import Path

import pytest

import tamp
from tamp.llm.planners.pruning import Pruner
from tamp.llm.planners.state import Node, Symbolic
from tamp.plan import Step
from tamp.search.statespace import reachable_states

DOMAINS = Path(__file__).resolve().parents[3] / "domains"


def _problem(folder: str, name: str):
    return tamp.load_problem(DOMAINS / folder / "problems" / name, tamp.load_domain(DOMAINS / folder / "domain.pddl"),
                             seed=0)  # fmt: skip


def _bfs_distance(task, state: int, mask: int, avoid: int = 0) -> int:
    """Steps to the nearest state holding every bit of ``mask`` and none of ``avoid`` (-1: none)."""
    seen, queue = {state: 0}, collections.deque([state])
    while queue:
        s = queue.popleft()
        if s & mask == mask and not s & avoid:
            return seen[s]
        for _, nxt in task.successors(s):
            if nxt not in seen:
                seen[nxt] = seen[s] + 1
                queue.append(nxt)
    return -1


@pytest.mark.parametrize("folder,name", [("tableenv", "task2-table-then-under.pddl"), ("blocks", "tower5.pddl")])
def test_distances_are_a_plain_search_s_from_each_state(folder, name):
    symbolic = Symbolic(_problem(folder, name))
    task, space = symbolic.task, reachable_states(symbolic.task)
    far = space.rows[-1]  # a state of the last BFS layer: its facts are far from the initial state
    value = sum(int(w) << (64 * k) for k, w in enumerate(far))
    facts = [i for i in range(task.num_facts) if value >> i & 1][:3]
    mask = sum(1 << f for f in facts)
    dist = space.distances(facts)
    assert dist.max() > 2 and (dist == 0).any()
    for i in range(0, len(space), max(1, len(space) // 40)):
        state = sum(int(w) << (64 * k) for k, w in enumerate(space.rows[i]))
        assert space.find(state) == i
        assert dist[i] == _bfs_distance(task, state, mask)
    assert space.find(1 << task.num_facts) == -1  # a bit no state has


def test_a_set_no_state_holds_is_unreachable_from_everywhere():
    symbolic = Symbolic(_problem("tableenv", "task2-table-then-under.pddl"))
    index = symbolic.task.fact_index
    dist = reachable_states(symbolic.task).distances([index[("on", "cyan", "rack")], index[("on", "cyan", "table")]])
    assert len(dist) > 100 and (dist == -1).all()


def _path(symbolic: Symbolic, steps: list[str]) -> Node:
    state, done = symbolic.init, []
    for text in steps:
        name, _, args = text.partition("(")
        step = Step(name, tuple(a.strip() for a in args.rstrip(")").split(",") if a.strip()))
        state = symbolic.apply(state, step)
        assert isinstance(state, int), text
        done.append(step)
    return Node(done, state, None, [])


def _pruner(goal: list[tuple], mode: str = "budget", max_steps: int = 10):
    symbolic = Symbolic(_problem("tableenv", "task2-table-then-under.pddl"))  # yellow, blue on the rack; cyan on the table
    return symbolic, Pruner(symbolic, reachable_states(symbolic.task), frozenset(goal), mode, max_steps)


def _why(pruner, symbolic, path: list[str], step: str, depth: int | None = None) -> str | None:
    node = _path(symbolic, path)
    name, _, args = step.partition("(")
    return pruner.why(node, Step(name, tuple(a.strip() for a in args.rstrip(")").split(",") if a.strip())),
                      len(path) if depth is None else depth)  # fmt: skip


def test_putting_back_what_was_just_picked_is_deferred_even_when_it_brings_the_goal_closer():
    symbolic, pruner = _pruner([("on", "yellow", "table")])
    assert _why(pruner, symbolic, ["pick(yellow)"], "place(yellow, rack)") == "undo"  # back to the start, 2 steps away
    assert _why(pruner, symbolic, ["pick(yellow)"], "place(yellow, table)") is None
    symbolic, pruner = _pruner([("on", "cyan", "rack")])
    # yellow back on the rack is the start again: 2 steps from cyan on the rack against 3 with
    # yellow in hand, closer, and still an undo (picking up an unmentioned box is always a
    # step away, so "closer" would let every pick-and-put-back through)
    assert _why(pruner, symbolic, ["pick(yellow)"], "place(yellow, rack)") == "undo"
    node = _path(symbolic, ["pick(yellow)"])
    back, down = (Step("place", ("yellow", "rack")), 0.9), (Step("place", ("yellow", "table")), 0.1)
    assert pruner.sort(node, [back, down], 1) == ([down], [back])  # deferred to a last tier, not dropped
    assert pruner.counts == {"undo": 1, "dead-end": 0, "budget": 0}


def test_a_return_after_a_geometry_only_step_is_not_an_undo():
    symbolic, pruner = _pruner([("inhand", "hook")])
    assert _why(pruner, symbolic, ["pick(hook)"], "place(hook, table)") == "undo"
    # pull changes only the geometry (its symbolic effect is empty): the scene after it is new
    assert _why(pruner, symbolic, ["pick(hook)", "pull(cyan, hook)"], "place(hook, table)") is None


def test_a_step_after_which_the_set_is_unreachable_is_a_dead_end_in_both_modes():
    for mode in ("budget", "dead-ends"):
        symbolic, pruner = _pruner([("on", "cyan", "rack")], mode)
        # under the rack, cyan can never be picked again
        assert _why(pruner, symbolic, ["pick(hook)"], "push(cyan, hook, rack)") == "dead-end"
        assert _why(pruner, symbolic, ["pick(hook)"], "place(hook, table)") == "undo"  # the start again: deferred
    symbolic, pruner = _pruner([("on", "cyan", "rack")], "none")
    assert _why(pruner, symbolic, ["pick(hook)"], "push(cyan, hook, rack)") is None


def test_a_step_after_which_the_set_is_more_steps_away_than_are_left_is_pruned_by_budget_only():
    symbolic, pruner = _pruner([("on", "cyan", "rack")], "budget", max_steps=3)
    assert _why(pruner, symbolic, [], "pick(yellow)") == "budget"  # place yellow, pick cyan, place cyan: 3 > 2 left
    assert _why(pruner, symbolic, [], "pick(cyan)") is None  # 1 step after it, 2 left
    assert _why(pruner, symbolic, [], "pick(yellow)", depth=0) == "budget"
    symbolic, pruner = _pruner([("on", "cyan", "rack")], "dead-ends", max_steps=3)
    assert _why(pruner, symbolic, [], "pick(yellow)") is None
    symbolic, pruner = _pruner([("on", "cyan", "rack")], "budget", max_steps=3)
    node = _path(symbolic, [])
    cyan, yellow = (Step("pick", ("cyan",)), 0.4), (Step("pick", ("yellow",)), 0.6)
    assert pruner.sort(node, [yellow, cyan], 0) == ([cyan], [])
    assert pruner.counts == {"undo": 0, "dead-end": 0, "budget": 1}


def test_distances_count_only_states_where_no_avoided_fact_holds():
    symbolic = Symbolic(_problem("tableenv", "task2-table-then-under.pddl"))
    index, space = symbolic.task.fact_index, reachable_states(symbolic.task)
    hook = [index[("inhand", "hook")]]
    plain, kept = space.distances(hook), space.distances(hook, [index[("on", "cyan", "table")]])
    start = space.find(symbolic.init)
    # the hook is one pick away; with cyan kept off the table, cyan goes to the rack first (pick, place, pick the hook)
    assert plain[start] == 1 and kept[start] == _bfs_distance(symbolic.task, symbolic.init,
        1 << index[("inhand", "hook")], 1 << index[("on", "cyan", "table")]) == 3  # fmt: skip



def test_a_set_unreachable_from_the_start_prunes_nothing():
    """A given set no state holds (cyan on the rack and on the table): every state would be a
    dead end, so the pruner steps aside and the search runs as without it."""
    symbolic, pruner = _pruner([("on", "cyan", "rack"), ("on", "cyan", "table")])
    assert pruner.distance(symbolic.init) is None
    assert _why(pruner, symbolic, ["pick(hook)"], "push(cyan, hook, rack)") is None


def test_the_state_space_is_given_up_past_its_cap_or_its_deadline():
    """Enumeration stops with no space when the states outnumber ``max_states`` or the
    deadline passes first (a run's share of its time); within both, every state is there."""
    from tamp.deadline import Deadline

    task = Symbolic(_problem("blocks", "tower5.pddl")).task
    space = reachable_states(task)
    assert space is not None and len(space) > 100
    assert reachable_states(task, max_states=len(space) - 1) is None
    assert reachable_states(task, deadline=Deadline.after(0.0)) is None
    assert len(reachable_states(task, deadline=Deadline.after(60.0))) == len(space)


def test_open_facts_say_which_literals_can_join_a_set_as_a_check_per_literal_does():
    """``open_facts`` answers, in one pass, what ``holding(...).any()`` answers per literal:
    which fact (and which negation) some state holding the set also holds."""
    symbolic = Symbolic(_problem("tableenv", "task2-table-then-under.pddl"))
    task, space = symbolic.task, reachable_states(symbolic.task)
    index = task.fact_index
    for chosen in ([], [index[("on", "cyan", "rack")]], [index[("inhand", "hook")]]):
        some, lacks = space.open_facts(chosen)
        for f in range(task.num_facts):
            assert bool(some >> f & 1) == bool(space.holding([*chosen, f]).any())
            assert bool(lacks >> f & 1) == bool(space.holding(chosen, [f]).any())
    assert space.open_facts([index[("on", "cyan", "rack")], index[("on", "cyan", "table")]]) == (0, 0)
