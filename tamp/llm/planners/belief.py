"""What an LLM planner believes the instruction asks for, and what follows from it.

One goal decoding per run (:func:`tamp.llm.planners.decoding.predict_goal_sets`) becomes a
:class:`GoalBelief`: the predicted sets with their posterior mass. text2motion steers and
stops by it, saycan values ``done()`` by it (``done_value="goals"``), hierarchical may, and
each planner's step budget covers the symbolic distance to its first set
(:func:`step_budget`).
"""

from __future__ import annotations

from dataclasses import dataclass

from tamp.errors import TampError
from tamp.llm.planners.decoding import GOAL_NORMALIZE, holds, predict_goal_sets, undominated
from tamp.llm.planners.probability import softmax
from tamp.llm.planners.pruning import Pruner, steps_to

DONE_VALUES = ("goals", "model")
SLACK = 4  # steps a budget keeps beyond the symbolic distance (the geometry may add some: the hook)


@dataclass(frozen=True)
class GoalBelief:
    """What a planner believes the instruction asks for: the predicted goal sets (best first,
    none contained in a better one), the atoms no set may hold, and each set's posterior mass."""

    sets: list[frozenset]
    forbidden: frozenset
    posterior: list[float]
    normalize: str = "sum"

    def mass(self, atoms) -> float:
        """The posterior mass of the sets that hold in ``atoms`` (0 when none does)."""
        return held_mass(atoms, self.sets, self.posterior, self.forbidden)

    def met(self, atoms) -> bool:
        """Whether the first (best) predicted set holds in ``atoms``: where a planner commits."""
        return holds(self.sets[0], self.forbidden, atoms)


def goal_belief(run, **options) -> GoalBelief:
    """:func:`predict_goal_sets` (with ``options``) as a :class:`GoalBelief`: the posterior is
    ``softmax(scores)`` over the decoded sets, and a set contained in a better-ranked one is
    dropped (reaching it would end a search before the better prediction holds)."""

    decoded = predict_goal_sets(run, **options)
    mass = dict(zip(decoded.sets, softmax(decoded.scores)))
    sets = undominated(decoded.sets)
    return GoalBelief(sets, decoded.forbidden, [mass[g] for g in sets], decoded.normalize)


def held_mass(atoms, goals: list[frozenset], posterior: list[float], avoid: frozenset = frozenset()) -> float:
    """The posterior mass of the ``goals`` that hold in ``atoms`` (0 when none does; none holds
    where an ``avoid`` atom does)."""
    atoms = atoms if isinstance(atoms, (set, frozenset)) else set(atoms)
    return sum(p for g, p in zip(goals, posterior) if holds(g, avoid, atoms))


def check_done_value(done_value: str) -> str:
    if done_value not in DONE_VALUES:
        raise TampError(f"done_value must be one of {', '.join(DONE_VALUES)}, not {done_value!r}")
    return done_value


def done_belief(run, done_value: str, lexical: float, extra: dict) -> GoalBelief | None:
    """The goal belief that values ``done()`` (``done_value="goals"``), its sets recorded in
    ``extra``; None when ``done()`` is the model's alone (``"model"``, or nothing decoded)."""
    if done_value != "goals":
        return None
    belief = goal_belief(run, normalize=GOAL_NORMALIZE, lexical=lexical)
    extra["predicted_goals"] = [sorted(run.vocab.atom_surface(a) for a in g) for g in belief.sets]
    if belief.forbidden:
        extra["forbidden"] = sorted(run.vocab.atom_surface(a) for a in belief.forbidden)
    return belief if belief.sets else None


def step_budget(distance: int | None, given: int | None, floor: int) -> int:
    """A planner's step budget: ``given``, else ``floor`` or the symbolic distance to the
    first predicted set plus :data:`SLACK`, whichever is more. A budget below the distance
    prunes every proposal at the first step (dev set of ``benchmarks/llm_new_domains.py``:
    rows of 11-15 steps ended so)."""
    return given if given is not None else max(floor, (distance or 0) + SLACK)


def step_limit(run, max_steps: int | None, belief: GoalBelief | None, prune: str = "none") -> int:
    """saycan's and hierarchical's step limit: :func:`step_budget`, with a floor of 12 unless a
    pruner steers towards the first predicted set at a known distance (then the distance and
    :data:`SLACK`: a floor would only leave a beam room to wander before it commits)."""
    if max_steps is not None:
        return max_steps
    distance = steps_to(run.symbolic, run.state_space, belief.sets[0], belief.forbidden) if belief else None
    return step_budget(distance, None, 0 if distance is not None and prune != "none" else 12)


def goal_pruner(run, belief: GoalBelief | None, prune: str, max_steps: int) -> Pruner | None:
    """saycan's and hierarchical's :class:`Pruner` against the first predicted set, within
    ``max_steps``; None without a belief or with ``prune="none"``."""
    if belief is None or prune == "none":
        return None
    return Pruner(run.symbolic, run.state_space, belief.sets[0], prune, max_steps, belief.forbidden)


def out_of_reach(pruner: Pruner | None, steps_left: int, state: int) -> str:
    """Why a pruned planner had nothing to offer at ``state``: the first predicted set is further
    than the ``steps_left`` (or unreachable); "" when it is not (or nothing is pruned)."""
    d = None if pruner is None else pruner.distance(state)
    if d is None or 0 <= d <= steps_left:
        return ""
    return ("the first predicted goal set cannot be reached from here" if d < 0 else
            f"the first predicted goal set is {d} steps away, more than the {steps_left} left of max_steps")
