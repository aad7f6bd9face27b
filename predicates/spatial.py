"""Spatial classifiers: ``on``, ``ontable``, ``clear`` and ``under``.

All decide from the scene's geometry alone (shapes and poses), with the tolerances
below; an object held by the hand rests on nothing and is not clear.
"""

from __future__ import annotations

import numpy as np

from tamp.geometry.classifiers import register_predicate
from tamp.geometry.surfaces import body, bounds, centre_xy, horizontal_faces, is_held, over
from tamp.geometry.scene import Scene

REST_GAP = 0.01  # a resting body's bottom is at most 1 cm above the supporting face (m)
CONTACT_TOLERANCE = 1e-3  # and at most 1 mm below it: sampled poses and meshes are not exact (m)
FOOTPRINT_TOLERANCE = 1e-3  # slack when one footprint must lie inside another (m)


@register_predicate("on")
def on(scene: Scene, a: str, b: str) -> bool:
    """``a`` rests on ``b``: a's bottom is within :data:`REST_GAP` above an upward face of
    ``b`` (a table's top, a rack's top plate) and a's xy centre is over that face."""
    if a == b or is_held(scene, a):
        return False
    lo, _ = bounds(body(scene, a))
    heights, triangles = horizontal_faces(body(scene, b), up=True)
    gap = lo[2] - heights
    near = (gap >= -CONTACT_TOLERANCE) & (gap <= REST_GAP)
    return bool(np.any(near & over(triangles, centre_xy(body(scene, a)))))


@register_predicate("ontable")
def ontable(scene: Scene, a: str) -> bool:
    """``a`` is movable and rests on a fixed body (the table, a shelf): blocks-world's ``ontable``."""
    return body(scene, a).movable and any(on(scene, a, f) for f in scene.fixed())


@register_predicate("clear")
def clear(scene: Scene, a: str) -> bool:
    """Nothing rests on ``a``, and ``a`` is not in the hand (as picking deletes ``clear``)."""
    body(scene, a)
    return not is_held(scene, a) and not any(on(scene, other, a) for other in scene.bodies if other != a)


@register_predicate("under")
def under(scene: Scene, a: str, b: str) -> bool:
    """``a`` is under ``b`` (a box under a rack): a's xy bounds lie inside b's, and a
    downward face of ``b`` over a's centre is no lower than a's top.

    A block that directly supports another is therefore under it, too.
    """
    if a == b or is_held(scene, a):
        return False
    lo_a, hi_a = bounds(body(scene, a))
    lo_b, hi_b = bounds(body(scene, b))
    if np.any(lo_a[:2] < lo_b[:2] - FOOTPRINT_TOLERANCE) or np.any(hi_a[:2] > hi_b[:2] + FOOTPRINT_TOLERANCE):
        return False
    heights, triangles = horizontal_faces(body(scene, b), up=False)
    above = heights >= hi_a[2] - CONTACT_TOLERANCE
    return bool(np.any(above & over(triangles, centre_xy(body(scene, a)))))
