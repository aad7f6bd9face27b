"""The state an LLM planner works in: the symbolic state (ground-task bitset) and the scene.

``relations`` are what the prompt shows: for a problem with a scene, the atoms the
predicate classifiers find true in the current (verified) scene; without a scene, the
symbolic state. Symbolic preconditions are checked on the ground task, the same model
``tamp.validate`` simulates.
"""

from __future__ import annotations

from dataclasses import dataclass

from tamp.grounding import GroundTask, ground
from tamp.model import Problem
from tamp.plan import Step
from tamp.llm.planners.parsing import DONE, GroundAtom, Rejection


class Symbolic:
    """The ground task with lookup of ground skills by (name, args)."""

    def __init__(self, problem: Problem):
        self.problem = problem
        self.task: GroundTask = ground(problem)
        self.by_step: dict[Step, list[int]] = {}
        for i, op in enumerate(self.task.ops):
            self.by_step.setdefault(Step(op.name, op.args), []).append(i)

    @property
    def init(self) -> int:
        return self.task.init

    def applicable(self, state: int) -> list[Step]:
        """Distinct ground skills applicable in ``state``, in grounding order."""
        out, seen = [], set()
        for i, _ in self.task.successors(state):
            op = self.task.ops[i]
            step = Step(op.name, op.args)
            if step not in seen:
                seen.add(step)
                out.append(step)
        return out

    def apply(self, state: int, step: Step) -> int | Rejection:
        """The successor state, or a precondition rejection."""
        if step.skill == DONE:
            return state
        ops = self.by_step.get(Step(step.skill, step.args))
        if not ops:
            return Rejection(_step_text(step), "precondition", f"{_step_text(step)} is never applicable in this problem")
        for i in ops:
            if self.task.ops[i].applicable(state):
                return self.task.ops[i].apply(state)
        return Rejection(_step_text(step), "precondition",
                         f"symbolic preconditions of {_step_text(step)} do not hold in the current state")  # fmt: skip

    def atoms(self, state: int) -> list[GroundAtom]:
        return [self.task.facts[i] for i in range(self.task.num_facts) if state >> i & 1]


def _step_text(step: Step) -> str:
    return str(step)


def scene_atoms(problem: Problem, scene) -> list[GroundAtom]:
    """The atoms the classifiers find true in ``scene``."""
    from tamp.geometry.initial_state import initial_atoms

    return [(a.predicate, *a.args) for a in initial_atoms(problem, scene)]


@dataclass
class Node:
    """One state of an LLM planner's search: steps so far, symbolic state, scene, verified chain."""

    steps: list[Step]
    symbolic: int
    scene: object | None  # the scene after the last verified step (None without geometry)
    chain: list  # VerifiedStep per step
    score: float = 0.0  # log of the accumulated planner score

    def relations(self, problem: Problem, symbolic: Symbolic) -> list[GroundAtom]:
        if self.scene is not None:
            return scene_atoms(problem, self.scene)
        return symbolic.atoms(self.symbolic)


def objects_of(problem: Problem) -> list[str]:
    """Objects shown to the LLM: constants and problem objects, as the files spell them."""
    return [problem.written(o) for o in problem.all_objects()]
