"""Damped least squares: the one joint update that IK and Cartesian paths share."""

from __future__ import annotations

import numpy as np


def dls_delta(jac: np.ndarray, err: np.ndarray, damping: float, max_step: float | None = None) -> np.ndarray:
    """Joint steps (N, dof) reducing task errors ``err`` (N, 6) through Jacobians ``jac``
    (N, 6, dof): J^T (J J^T + damping^2 I)^-1 err, each row scaled down so that no joint
    moves more than ``max_step`` (DLS overshoots when far from the target)."""
    jjt = jac @ np.swapaxes(jac, 1, 2) + (damping**2) * np.eye(jac.shape[1])
    dq = np.einsum("nji,nj->ni", jac, np.linalg.solve(jjt, err[:, :, None])[:, :, 0])
    if max_step is not None:
        biggest = np.abs(dq).max(axis=1, keepdims=True)
        dq *= np.minimum(1.0, max_step / np.maximum(biggest, 1e-12))
    return dq
