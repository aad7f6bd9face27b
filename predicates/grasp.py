"""Gripper classifiers: ``inhand`` and ``handempty`` (from the scene's held object)."""

from __future__ import annotations

from tamp.geometry.classifiers import register_predicate
from tamp.geometry.surfaces import body, is_held
from tamp.geometry.scene import Scene


@register_predicate("inhand")
def inhand(scene: Scene, a: str) -> bool:
    """The hand holds ``a``."""
    body(scene, a)
    return is_held(scene, a)


@register_predicate("handempty")
def handempty(scene: Scene) -> bool:
    """The hand holds nothing."""
    return scene.held is None
