"""The one rotation log (tamp.geometry.transforms.rotation_log), which IK and Cartesian paths share."""

from __future__ import annotations

import math

import numpy as np
import pytest

from tamp.geometry.transforms import rotation_log


def rodrigues(w: np.ndarray) -> np.ndarray:
    angle = float(np.linalg.norm(w))
    if angle == 0.0:
        return np.eye(3)
    k = w / angle
    kx = np.array([[0, -k[2], k[1]], [k[2], 0, -k[0]], [-k[1], k[0], 0]])
    return np.eye(3) + math.sin(angle) * kx + (1 - math.cos(angle)) * kx @ kx


@pytest.mark.parametrize("angle", [0.0, 1e-10, 1e-7, 0.3, 2.0, math.pi - 1e-5, math.pi - 1e-8, math.pi])
def test_rotation_log_inverts_rodrigues_up_to_pi(angle):
    """Near pi the axis comes from (R + I) / 2: it used to be off by a factor in one component."""
    rng = np.random.default_rng(7)
    axes = rng.normal(size=(50, 3))
    axes /= np.linalg.norm(axes, axis=1, keepdims=True)
    rotations = np.stack([rodrigues(a * angle) for a in axes])
    logs = rotation_log(rotations)
    assert np.allclose(np.linalg.norm(logs, axis=1), angle, atol=1e-4)
    back = np.stack([rodrigues(w) for w in logs])
    assert np.abs(back - rotations).max() < 1e-4
