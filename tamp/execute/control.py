"""Time parametrisation of a joint-space waypoint path within the arm's velocity limits.

The verified path is piecewise linear in joint space. Each piece gets the shortest duration
at which no joint exceeds ``fraction`` of its velocity limit; the whole path is then run
through a trapezoidal time scaling (the path's clock ramps up over :data:`RAMP` seconds and
down again), so the reference starts and stops at rest and never exceeds the scaled limits.
The reference is what the joint motors track; its velocity is their feed-forward.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

RAMP = 0.2  # s over which the path clock accelerates from rest (and decelerates to it)
MIN_PIECE = 1e-3  # s: the shortest duration of one waypoint-to-waypoint piece


@dataclass
class JointTrajectory:
    """q(t) along ``waypoints``: piece ``k`` takes ``durations[k]`` seconds of path time, and the
    path time advances by a trapezoid with a ramp of ``ramp`` seconds."""

    waypoints: np.ndarray  # (N, dof)
    knots: np.ndarray  # (N,) cumulative path time at each waypoint, knots[0] = 0
    ramp: float

    @classmethod
    def fit(cls, waypoints, vmax, fraction: float, ramp: float = RAMP) -> "JointTrajectory":
        """The fastest parametrisation with every joint within ``fraction * vmax``."""
        path = np.atleast_2d(np.asarray(waypoints, dtype=float))
        speed = fraction * np.asarray(vmax, dtype=float)
        pieces = np.abs(np.diff(path, axis=0)) / speed if len(path) > 1 else np.zeros((0, path.shape[1]))
        durations = np.maximum(pieces.max(axis=1, initial=0.0), MIN_PIECE) if len(pieces) else np.zeros(0)
        knots = np.concatenate([[0.0], np.cumsum(durations)])
        return cls(path, knots, min(ramp, float(knots[-1])))

    @property
    def path_time(self) -> float:
        return float(self.knots[-1])

    @property
    def duration(self) -> float:
        """Wall (simulated) seconds from rest to rest: the path time plus one ramp."""
        return self.path_time + self.ramp

    def _clock(self, t: float) -> tuple[float, float]:
        """(path time, its rate) at time ``t``: a trapezoid with unit cruise rate."""
        T, r = self.path_time, self.ramp
        if r <= 0.0:
            return min(max(t, 0.0), T), 1.0 if 0.0 <= t < T else 0.0
        t = min(max(t, 0.0), T + r)
        if t < r:
            return t * t / (2 * r), t / r
        if t <= T:
            return t - r / 2, 1.0
        left = T + r - t
        return T - left * left / (2 * r), left / r

    def at(self, t: float) -> tuple[np.ndarray, np.ndarray, int]:
        """(q, qd, index of the waypoint being approached) at time ``t`` since the start."""
        s, rate = self._clock(t)
        if len(self.waypoints) == 1:
            return self.waypoints[0].copy(), np.zeros_like(self.waypoints[0]), 0
        k = int(np.clip(np.searchsorted(self.knots, s, side="right") - 1, 0, len(self.knots) - 2))
        span = self.knots[k + 1] - self.knots[k]
        u = (s - self.knots[k]) / span
        step = self.waypoints[k + 1] - self.waypoints[k]
        q = self.waypoints[k] + min(max(u, 0.0), 1.0) * step
        return q, step / span * rate, k + 1
