"""Geometric skill implementations, bound to a domain's skills by name.

A domain skill such as ``(:skill pick ...)`` is executed by the implementation
registered here under the same name::

    from skills import register_skill, SkillImplementation

    @register_skill("pick")
    class Pick(SkillImplementation):
        ...

Each implementation samples its continuous parameters (grasps, placements, hook poses),
predicts the scene after the skill, and checks feasibility (IK, collision, motion plan).
"""

from skills.base import SkillImplementation
from tamp.registry import Registry

SKILLS: Registry[type[SkillImplementation]] = Registry("skill implementation")
register_skill = SKILLS.register

__all__ = ["SKILLS", "SkillImplementation", "register_skill"]

# The built-in implementations register themselves on import.
from skills import hook, manipulation  # noqa: E402,F401
