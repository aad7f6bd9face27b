"""The interface every geometric skill implementation provides, what a check returns, and
the registry that binds a domain's skills to implementations by name.

An implementation package registers its classes under the entry-point group ``tamp.skills``
(``pick = skills.manipulation:Pick`` in its ``setup.cfg``): the engine knows the names
without importing anything and imports the module on first use, so it names no
implementation package. Code can also register directly::

    from tamp.verify.skills import SkillImplementation, register_skill

    @register_skill("pick")
    class Pick(SkillImplementation):
        ...

Each implementation samples its continuous parameters (grasps, placements, hook poses),
predicts the scene after the skill, and checks feasibility (IK, collision, motion plan).
The Panda/TableEnv implementations live in the top-level ``skills/`` package.
"""

from __future__ import annotations

from abc import ABC, abstractmethod
from dataclasses import dataclass, field
from typing import TYPE_CHECKING, Any, Iterator

import numpy as np

from tamp.geometry.scene import Scene
from tamp.registry import Registry

if TYPE_CHECKING:  # the context imports robot models; skills only need its type here
    from tamp.verify.context import GeometryContext


@dataclass
class Segment:
    """One piece of a skill's motion: a joint path and what the hand carries or moves.

    ``kind`` is transit, approach, retreat, transfer, pull or push; ``held`` is the body
    rigidly attached to the hand; ``pushed`` a body moved by contact (pull/push with the hook).
    """

    kind: str
    path: np.ndarray
    held: str | None = None
    pushed: str | None = None


@dataclass
class StepOutcome:
    """The result of checking one step with one parameter sample.

    On success ``scene`` is the scene after the step and ``segments`` the motions; on
    failure ``reason`` says why (no IK, in collision with X, no path within T s), and
    ``independent`` says that the failure holds whatever the earlier steps chose (an
    unmoved box out of the arm's reach), so backtracking into them cannot help.
    """

    ok: bool
    reason: str = ""
    independent: bool = False
    scene: Scene | None = None
    segments: list[Segment] = field(default_factory=list)
    params: dict[str, Any] = field(default_factory=dict)


class SkillImplementation(ABC):
    """A skill's geometric side: parameter sampler, effect model and feasibility check.

    ``args`` are the symbolic arguments of the step, e.g. ``("red",)`` for ``(pick red)``.
    """

    name: str = ""

    @abstractmethod
    def sample(self, ctx: "GeometryContext", scene: Scene, args: tuple[str, ...]) -> Iterator[dict[str, Any]]:
        """Candidate continuous parameters (grasp, placement pose, hook pose) for this step."""

    def unsampleable(self, ctx: "GeometryContext", scene: Scene, args: tuple[str, ...]) -> bool:
        """True when ``sample`` yielding nothing here would yield nothing whatever the earlier
        steps chose (so the verifier need not backtrack into them). Default: not known."""
        return False

    @abstractmethod
    def effect(self, ctx: "GeometryContext", scene: Scene, args: tuple[str, ...], params: dict[str, Any]) -> Scene:
        """The scene after the step with ``params``, without planning motions (a fast model)."""

    @abstractmethod
    def check(self, ctx: "GeometryContext", scene: Scene, args: tuple[str, ...], params: dict[str, Any]) -> StepOutcome:
        """Feasibility of the step: IK, collisions and motion plans, with the resulting scene."""


SKILLS: Registry[type[SkillImplementation]] = Registry("skill implementation", entry_points="tamp.skills")
register_skill = SKILLS.register

__all__ = ["SKILLS", "Segment", "SkillImplementation", "StepOutcome", "register_skill"]
