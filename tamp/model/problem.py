"""Problems: objects, initial state, goal, an optional natural-language instruction and scene."""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import TYPE_CHECKING

from tamp.errors import SourcePos
from tamp.model.domain import Domain
from tamp.model.formulas import TRUE, Atom, Formula

if TYPE_CHECKING:  # the symbolic model does not import the geometry stack
    from tamp.geometry.scene import Scene
    from tamp.geometry.scene_spec import SceneSpec


@dataclass
class Problem:
    """A planning problem over a domain.

    ``objects`` maps object names to types; ``init`` lists the true ground atoms (closed
    world, so ``negative_init``, the ``(not ...)`` facts of ``:init``, is only checked);
    ``instruction`` is the task in natural language for LLM planners.

    A geometric problem has a ``scene`` (its ``(:scene ...)`` section, or the file named
    by ``scene_file``, relative to the problem file); :func:`tamp.load_problem` samples it
    into ``initial_scene`` and, when the problem has no ``:init``, computes ``init`` from
    that scene with the predicate classifiers.
    """

    name: str
    domain: Domain
    objects: dict[str, str] = field(default_factory=dict)
    init: list[Atom] = field(default_factory=list)
    negative_init: list[Atom] = field(default_factory=list)
    goal: Formula = TRUE
    instruction: str | None = None
    domain_name: str | None = None
    requirements: tuple[str, ...] = ()
    file: str | None = None
    source: str | None = field(default=None, repr=False)
    positions: dict[str, SourcePos] = field(default_factory=dict, repr=False)
    spelling: dict[str, str] = field(default_factory=dict, repr=False, compare=False)  # as Domain.spelling
    scene: SceneSpec | None = field(default=None, repr=False)
    scene_file: str | None = None
    initial_scene: Scene | None = field(default=None, repr=False)
    seed: int | None = None  # the seed load_problem sampled the scene with; planners default to it

    def planning_seed(self, seed: int | None = None) -> int:
        """The seed a planner uses: ``seed`` when given, else the problem's own, else 0.

        One seed per run: the one that sampled the scene also seeds geometric sampling and
        LLM decoding, so ``load_problem(..., seed=s)`` then ``plan(problem)`` is one run."""
        if seed is not None:
            return int(seed)
        return 0 if self.seed is None else int(self.seed)

    def all_objects(self) -> dict[str, str]:
        """Domain constants and problem objects, name -> type."""
        return {**self.domain.constants, **self.objects}

    def written(self, name: str) -> str:
        """``name`` as the problem or domain file wrote it (``filmA`` for ``filma``)."""
        return self.spelling.get(name) or self.domain.written(name)

    def objects_of_type(self, type_name: str) -> list[str]:
        """Objects (constants first, then declaration order) whose type is ``type_name`` or a subtype."""
        return [o for o, t in self.all_objects().items() if self.domain.is_subtype(t, type_name)]

    def to_pddl(self) -> str:
        from tamp.model.writers import WRITERS

        return WRITERS.get("problem")(self)
