"""Inverse kinematics of the tcp: damped least squares with joint limits and random restarts.

Every answer is confirmed by forward kinematics (``robot.tcp``) against the tolerances before
it is returned; an unconfirmed configuration is never returned.

The restarts run together as one numpy batch (each iteration is one batched Jacobian and one
batched 6x6 solve), so twenty restarts cost little more than one. Results are deterministic for
a given generator state: the seed is tried first, then the restarts, and among restarts that
converge in the same iteration the lowest-numbered one wins.
"""

from __future__ import annotations

import numpy as np

from tamp.geometry.dls import dls_delta
from tamp.geometry.robot import RobotModel
from tamp.geometry.transforms import rotation_log

__all__ = ["orientation_error", "pose_error", "rotation_log", "solve_ik"]

DAMPING = 0.05  # lambda of the damped pseudo-inverse (rad, m): keeps steps bounded near singularities
MAX_STEP = 0.4  # rad: the largest joint change per iteration (DLS overshoots when far off)
STALL_ITERS = 25  # iterations without a 1 % error decrease before a run is abandoned


def orientation_error(current: np.ndarray, target: np.ndarray, free_yaw: bool = False) -> np.ndarray:
    """(N, 3) rotation vectors taking ``current`` onto ``target`` orientations (world frame).

    With ``free_yaw`` only the z axes must agree: the error is the shortest rotation taking the
    current z axis onto the target's, so any rotation about the target z is accepted.
    """
    rc, rt = current[:, :3, :3], target[..., :3, :3]
    if not free_yaw:
        return rotation_log(rt @ np.swapaxes(rc, 1, 2))
    zc = rc[:, :, 2]
    zt = np.broadcast_to(rt[..., :, 2], zc.shape)
    axis = np.cross(zc, zt)
    sin = np.linalg.norm(axis, axis=1)
    angle = np.arctan2(sin, np.sum(zc * zt, axis=1))
    # Antiparallel z axes: any axis perpendicular to z works; take the current x axis.
    axis = np.where((sin > 1e-9)[:, None], axis / np.maximum(sin, 1e-12)[:, None], rc[:, :, 0])
    return axis * angle[:, None]


def pose_error(current: np.ndarray, target: np.ndarray, free_yaw: bool = False) -> tuple[np.ndarray, np.ndarray]:
    """Position errors (N,) in metres and orientation errors (N,) in radians."""
    pos = np.linalg.norm(target[..., :3, 3] - current[:, :3, 3], axis=-1)
    ang = np.linalg.norm(orientation_error(current, target, free_yaw), axis=1)
    return pos, ang


def _dls_step(
    robot: RobotModel, Q: np.ndarray, target: np.ndarray, free_yaw: bool
) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """One damped-least-squares step for every row of ``Q``: (new Q, position error, angle error)."""
    jac, tcp = robot.jacobian_batch(Q)
    err = np.concatenate([target[:3, 3] - tcp[:, :3, 3], orientation_error(tcp, target, free_yaw)], axis=1)
    if free_yaw:
        # Rotation about the current tool z is free: drop it from the task so DLS does not fight it.
        z = tcp[:, :3, 2]
        jac = jac.copy()
        jac[:, 3:] -= z[:, :, None] * np.einsum("ni,nij->nj", z, jac[:, 3:])[:, None, :]
    dq = dls_delta(jac, err, DAMPING, MAX_STEP)
    new_q = np.clip(Q + dq, robot.lower, robot.upper)
    return new_q, np.linalg.norm(err[:, :3], axis=1), np.linalg.norm(err[:, 3:], axis=1)


def _converge(
    robot: RobotModel,
    Q: np.ndarray,
    target: np.ndarray,
    free_yaw: bool,
    position_tol: float,
    angle_tol: float,
    max_iters: int,
) -> np.ndarray | None:
    """Iterate DLS on the batch ``Q``; the first confirmed solution (lowest row) or None."""
    Q = Q.copy()
    active = np.ones(len(Q), dtype=bool)
    best = np.full(len(Q), np.inf)
    since_best = np.zeros(len(Q), dtype=np.int64)
    for _ in range(max_iters + 1):
        idx = np.flatnonzero(active)
        if len(idx) == 0:
            return None
        new_q, pos, ang = _dls_step(robot, Q[idx], target, free_yaw)
        done = (pos <= position_tol) & (ang <= angle_tol)  # errors at Q[idx], before the step
        for row in idx[done]:  # lowest row first: deterministic choice
            answer = _confirmed(robot, Q[row], target, free_yaw, position_tol, angle_tol)
            if answer is not None:
                return answer
        score = pos + 0.1 * ang  # m + rad/10: a run is "improving" if this drops by 1 %
        improved = score < 0.99 * best[idx]
        best[idx] = np.where(improved, score, best[idx])
        since_best[idx] = np.where(improved, 0, since_best[idx] + 1)
        active[idx[since_best[idx] > STALL_ITERS]] = False
        active[idx[done]] = False  # converged but failed confirmation (cannot happen in practice)
        Q[idx] = new_q
    return None


def _confirmed(
    robot: RobotModel, q: np.ndarray, target: np.ndarray, free_yaw: bool, position_tol: float, angle_tol: float
) -> np.ndarray | None:
    """``q`` if ``robot.tcp(q)`` meets the tolerances and the limits, else None."""
    if not robot.within_limits(q):
        return None
    pos, ang = pose_error(robot.tcp(q)[None], target, free_yaw)
    return q.copy() if pos[0] <= position_tol and ang[0] <= angle_tol else None


def solve_ik(
    robot: RobotModel,
    target: np.ndarray,
    seed_q=None,
    rng: np.random.Generator | None = None,
    restarts: int = 20,
    position_tol: float = 1e-3,
    angle_tol: float = 1e-2,
    max_iters: int = 200,
    free_yaw: bool = False,
) -> np.ndarray | None:
    """A configuration whose tcp is at the 4x4 ``target`` (world frame), or None.

    Tries ``seed_q`` first (when given), then ``restarts`` configurations drawn uniformly within
    the limits from ``rng`` (default: a generator seeded with 0, so calls are reproducible).
    ``position_tol`` is in metres, ``angle_tol`` in radians (the angle of the residual
    rotation, or with ``free_yaw`` the angle between the tool z axes). Targets farther than the
    arm's reach bound are rejected at once.
    """
    target = np.asarray(target, dtype=float)
    rng = np.random.default_rng(0) if rng is None else rng
    anchor, reach = robot.reach()
    if np.linalg.norm(target[:3, 3] - anchor) > reach + position_tol:
        return None
    args = (target, free_yaw, position_tol, angle_tol, max_iters)
    if seed_q is not None:
        seed = np.clip(np.asarray(seed_q, dtype=float), robot.lower, robot.upper)[None]
        answer = _converge(robot, seed, *args)
        if answer is not None:
            return answer
    if restarts <= 0:
        return None
    return _converge(robot, robot.sample(rng, restarts), *args)
