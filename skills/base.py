"""The interface every geometric skill implementation provides."""

from __future__ import annotations

from abc import ABC, abstractmethod
from typing import Any, Iterator


class SkillImplementation(ABC):
    """A skill's geometric side: parameter sampler, effect model and feasibility check.

    ``scene`` is the geometric state; ``args`` are the symbolic arguments of the step,
    e.g. ``("red_box",)`` for ``(pick red_box)``.
    """

    name: str = ""

    @abstractmethod
    def sample(self, scene: Any, args: tuple[str, ...], rng: Any) -> Iterator[Any]:
        """Candidate continuous parameters (grasp, placement pose, ...) for this step."""

    @abstractmethod
    def effect(self, scene: Any, args: tuple[str, ...], params: Any) -> Any:
        """The scene after executing the step with ``params``."""

    @abstractmethod
    def check(self, scene: Any, args: tuple[str, ...], params: Any) -> Any:
        """Feasibility of the step: IK, collisions and a motion plan, or the reason it fails."""
