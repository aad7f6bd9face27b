"""Geometric predicate classifiers, bound to a domain's predicates by name.

A classifier decides a ground atom from the scene, e.g. whether ``(on red_box rack)``
holds; the symbolic state of a geometric problem is computed from them::

    from predicates import register_predicate

    @register_predicate("on")
    def on(scene, a, b) -> bool:
        ...

Built in (importing this package registers them):

* :mod:`predicates.spatial` -- ``on``, ``ontable``, ``clear``, ``under``
* :mod:`predicates.grasp` -- ``inhand``, ``handempty``
* :mod:`predicates.reach` -- ``inworkspace`` (an approximation; IK is the real test)
"""

from typing import Any, Callable

from tamp.registry import Registry

Classifier = Callable[..., bool]
PREDICATES: Registry[Classifier] = Registry("predicate classifier")
register_predicate = PREDICATES.register


def classify(scene: Any, predicate: str, args: tuple[str, ...]) -> bool:
    """Whether ``(predicate *args)`` holds in ``scene``, by the registered classifier."""
    return bool(PREDICATES.get(predicate)(scene, *args))


# Imported last: these modules register their classifiers with the registry above.
from predicates import grasp, reach, spatial  # noqa: E402

__all__ = ["PREDICATES", "Classifier", "classify", "grasp", "reach", "register_predicate", "spatial"]
