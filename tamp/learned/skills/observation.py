"""The learned skill models' input, read from the simulated world each control tick."""

from __future__ import annotations

from typing import TYPE_CHECKING

import numpy as np

from tamp.learned.skills.model import features

if TYPE_CHECKING:
    from tamp.execute.physics import PhysicsWorld


def observation(world: "PhysicsWorld", args: list[str], k: int, last_q: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """(the skill model's input now, the joints ``q``): the argument bodies in the tcp frame
    (``k`` slots), fingers, q, and q's change since ``last_q``, as :mod:`tamp.learned.skills.demos` records them."""
    q = np.asarray(world.q())
    objects = np.zeros((k, 7))
    mask = np.zeros(k)
    for i, name in enumerate(args[:k]):
        local = world.hand_to_object(name)
        objects[i] = (*local.position, *local.quat)
        mask[i] = 1.0
    x = features(objects[None], mask[None], np.asarray(world.fingers())[None], q[None], (q - last_q)[None])
    return x[0], q


__all__ = ["observation"]
