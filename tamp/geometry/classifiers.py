"""The predicate classifiers' registry: a domain's predicates bound to classifiers by name.

A classifier decides a ground atom from the scene, e.g. whether ``(on red_box rack)``
holds; the symbolic state of a geometric problem is computed from them
(:mod:`tamp.geometry.initial_state`). An implementation package declares its classifiers
under the entry-point group ``tamp.predicates`` (``on = predicates.spatial:on``), so the
engine knows their names without importing anything and names no implementation package;
code can also register directly::

    from tamp.geometry.classifiers import register_predicate

    @register_predicate("on")
    def on(scene, a, b) -> bool:
        ...

The Panda/TableEnv classifiers live in the top-level ``predicates/`` package.
"""

from __future__ import annotations

from typing import Any, Callable

from tamp.registry import Registry

Classifier = Callable[..., bool]
PREDICATES: Registry[Classifier] = Registry("predicate classifier", entry_points="tamp.predicates")
register_predicate = PREDICATES.register


def classify(scene: Any, predicate: str, args: tuple[str, ...]) -> bool:
    """Whether ``(predicate *args)`` holds in ``scene``, by the registered classifier."""
    return bool(PREDICATES.get(predicate)(scene, *args))


__all__ = ["PREDICATES", "Classifier", "classify", "register_predicate"]
