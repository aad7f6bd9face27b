"""What a plan leaves behind: the state of its verified final scene, by the predicate classifiers.

Shared by the LLM planners' final check (:meth:`tamp.llm.planners.common.Run.finish`) and by
``tamp compare``'s scoring (:func:`tamp.compare.runner.judge`), so that a planner's
``solved`` and compare's verdict read the same state.
"""

from __future__ import annotations

from typing import TYPE_CHECKING

if TYPE_CHECKING:
    from tamp.model import Problem
    from tamp.plan import Plan


def scene_state(problem: Problem, scene) -> frozenset:
    """The ground atoms (tuples) the predicate classifiers find true in ``scene``."""
    from tamp.geometry.initial_state import initial_atoms

    return frozenset((a.predicate, *a.args) for a in initial_atoms(problem, scene))


def verified_geometry(plan: Plan) -> bool:
    """The plan carries replay geometry for exactly its steps (as geometric verification writes it)."""
    geometry = getattr(plan, "geometry", None)
    if not geometry or geometry.get("final_scene") is None:
        return False
    return [s.get("step") for s in geometry.get("steps", [])] == [str(s) for s in plan.steps]


def final_state(problem: Problem, plan: Plan) -> frozenset:
    """The state the plan leaves: classified from its verified final scene, or simulated symbolically."""
    if verified_geometry(plan):
        from tamp.verify.replay import scene_from_data

        geometry = plan.geometry
        return scene_state(problem, scene_from_data(geometry["final_scene"], geometry["robot"]))
    if problem.initial_scene is not None and not plan.steps:
        return scene_state(problem, problem.initial_scene)
    from tamp.validate import simulate

    states, _ = simulate(problem, plan.steps)
    return states[-1]  # the last state reached (up to the first inapplicable step)


def goal_holds(problem: Problem, state) -> bool:
    """Whether ``problem``'s formal goal holds in ``state`` (a set of ground atom tuples)."""
    from tamp.validate import Evaluator

    return bool(Evaluator(problem).holds(problem.goal, frozenset(state), {}))
