"""Which proposed skills an LLM planner's search need not verify (those after which the
predicted goal set cannot be reached in the steps left) and which it verifies last (those
that undo the path).

Both are symbolic checks on the ground task, far cheaper than the geometric verification
they save. The first is sound: every verified plan is symbolically valid, so a state from
which no symbolic plan reaches the set within the remaining steps has no geometric one
either (the geometry can only add steps, such as fetching the hook). The second is a rule
of the search: a greedy search that returns to a symbolic state it has left (``pick(red)``
then ``place(red, rack)`` with red on the rack before) has spent two steps on nothing. Such
a return is deferred, not pruned: it is verified only when no other proposal at the node is
feasible (putting the hook down again, to move a box first, may be the only way on). A
return after a step that changed only the geometry (``pull``, whose symbolic effect is
empty, brings a box within reach) is no undo.

Measured on the instruction suites (docs/llm.md, *Pruning the text2motion search*): the search
had spent its steps putting back what it had just picked up, and had pushed a box under the
rack that the predicted set wanted on it (after which no ``pick`` of it applies). An earlier
rule pruned an undo unless it brought the set closer; since picking up a box the set does
not mention is always a step away, that let picking it up and putting it back through
(te-v6: a 14-step plan that picked red from the rack and put it back twice).
"""

from __future__ import annotations

from tamp.errors import TampError
from tamp.llm.planners.parsing import Rejection, split_literals
from tamp.llm.planners.state import Node, Symbolic
from tamp.plan import Step
from tamp.search.statespace import StateSpace

PRUNE = ("none", "dead-ends", "budget")


def check_prune(prune: str, planner: str) -> str:
    if prune not in PRUNE:
        raise TampError(f"{planner} prune must be one of {', '.join(PRUNE)}, not {prune!r}")
    return prune


def steps_to(symbolic: Symbolic, space: StateSpace | None, goal: frozenset,
             avoid: frozenset = frozenset()) -> int | None:  # fmt: skip
    """Symbolic steps from the initial state to a state where ``goal`` holds (None when the
    state space is not enumerable or ``goal`` is unreachable)."""
    dist = goal_distances(symbolic, space, goal, avoid)
    return None if dist is None else int(dist[space.find(symbolic.init)])


def goal_distances(symbolic: Symbolic, space: StateSpace | None, goal: frozenset, avoid: frozenset = frozenset()):
    """Each enumerated state's steps to a state where ``goal`` holds and no ``avoid`` atom
    does; None without a state space, with atoms outside the task, or when the initial state
    cannot reach ``goal`` at all."""
    index = symbolic.task.fact_index
    wanted, false = split_literals(goal)
    false += list(avoid)
    if space is None or not all(a in index for a in wanted):
        return None
    dist = space.distances([index[a] for a in wanted], [index[a] for a in false if a in index])
    start = space.find(symbolic.init)
    return dist if start >= 0 and dist[start] >= 0 else None


class Pruner:
    """Prunes or defers a node's proposals against ``goal`` (the first predicted set; with
    ``avoid`` atoms, a state holds it only where none of them does).

    ``mode``: ``"budget"`` prunes the steps after which ``goal`` is more steps away than are
    left of ``max_steps``; ``"dead-ends"`` prunes those after which ``goal`` is unreachable;
    both defer undoing steps to a last tier; ``"none"`` prunes and defers nothing. Without
    an enumerable state space (:mod:`tamp.search.statespace`), or when ``goal`` is
    unreachable from the initial state (a given set may be), nothing is pruned.
    """

    def __init__(self, symbolic: Symbolic, space: StateSpace | None, goal: frozenset, mode: str,
                 max_steps: int, avoid: frozenset = frozenset()) -> None:  # fmt: skip
        self.symbolic = symbolic
        self.mode = mode
        self.max_steps = max_steps
        self.counts = {"undo": 0, "dead-end": 0, "budget": 0}
        self.space = space  # kept under "none" too: the distance sets the search's depth
        self.dist = goal_distances(symbolic, space, goal, avoid)  # None: nothing to steer towards

    def distance(self, state: int) -> int | None:
        """Steps from ``state`` to the goal set; -1 when unreachable, None when unknown."""
        if self.dist is None:
            return None
        i = self.space.find(state)
        return int(self.dist[i]) if i >= 0 else -1

    def why(self, node: Node, step: Step, depth: int, left: set[int] | None = None) -> str | None:
        """Why ``step`` at ``node`` (the ``depth``-th step, from 0) is pruned (``"dead-end"``,
        ``"budget"``) or deferred (``"undo"``), or None. ``left``: :meth:`_left` of ``node``,
        when the caller has it."""
        if self.mode == "none":
            return None
        nxt = self.symbolic.apply(node.symbolic, step)
        if isinstance(nxt, Rejection):
            return None  # not applicable: the verifier says so, with its reason
        d = self.distance(nxt)
        if d is None:
            return None
        if d < 0:
            return "dead-end"
        if self.mode == "budget" and d > self.max_steps - depth - 1:
            return "budget"
        if nxt != node.symbolic and nxt in (self._left(node) if left is None else left):
            return "undo"
        return None

    def sort(self, node: Node, ranked: list, depth: int) -> tuple[list, list]:
        """``ranked`` ((step, score) pairs, best first) as (kept, deferred), each in order,
        without the pruned; counted by reason."""
        kept, deferred = [], []
        left = self._left(node) if self.dist is not None and self.mode != "none" else None  # the path, replayed once
        for pair in ranked:
            why = self.why(node, pair[0], depth, left)
            if why:
                self.counts[why] += 1
            if why is None:
                kept.append(pair)
            elif why == "undo":
                deferred.append(pair)
        return kept, deferred

    def tiers(self, node: Node, steps: list[Step], depth: int) -> list[list[Step]]:
        """``steps`` (the options at ``node``, the ``depth``-th step) as the tiers a planner
        tries in turn: those kept, then the deferred; pruned ones are in neither, empty tiers
        are left out."""
        kept, deferred = self.sort(node, [(s, None) for s in steps], depth)
        return [[s for s, _ in tier] for tier in (kept, deferred) if tier]

    def _left(self, node: Node) -> set[int]:
        """The symbolic states ``node``'s path left since its last geometry-only step."""
        states = [self.symbolic.init]
        for step in node.steps:
            states.append(self.symbolic.apply(states[-1], step))
        out: set[int] = set()
        for j in range(len(states) - 2, -1, -1):
            if states[j + 1] == states[j]:
                break  # a step that changed only the geometry: what came before may be worth revisiting
            out.add(states[j])
        return out
