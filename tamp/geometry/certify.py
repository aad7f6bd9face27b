"""Certified edge checks: a joint-space path is free *between* its checked states too.

A discrete check at 0.005 rad per joint certifies nothing between its states; this module
proves whole segments free by conservative advancement, in numpy batches.

The certificate. For every checked pair (robot part against a scene body, or two robot
parts) :meth:`CollisionWorld.pair_radii` gives a row ``r`` such that between configurations
``q`` and ``q'`` the pair's two sides move at most ``r . |q' - q|`` relative to each other
(see :meth:`RobotModel.joint_radii` for why), and the same holds for every configuration of
the segment ``[q, q']`` since no joint moves further than at ``q'``. If the pair's clearance
(distance less the contact distance) is ``c(q)`` at ``q``, it is apart at every ``q''`` with
``r . |q'' - q| < c(q)``. On a segment ``[a, b]`` with ``B = r . |b - a|``, a point at fraction
``t`` is covered from ``a`` when ``t B < c(a)`` and from ``b`` when ``(1 - t) B < c(b)``; one
of the two holds for every ``t`` whenever ``c(a) + c(b) > B``. A segment where that holds for
every pair is free.

The check. Each edge is cut into segments of at most ``first_step`` rad per joint; the
clearances at their ends are bounded from below by the pairs' bounding-box gaps, all states in
one batch (:meth:`CollisionWorld.clearance_bounds`). Where that does not certify a segment,
the failing pairs' exact FCL clearances (less :data:`DISTANCE_TOLERANCE`) are computed at its
ends; where that does not either, the segment is cut into as many pieces as the clearance
found suggests, and the pieces go through the same rounds. A piece of at most ``min_step``
rad per joint is not cut further: both its ends are checked with ``check_batch`` instead (the
discrete guarantee at ``min_step``, only where the robot is that close to contact). A state
the discrete check finds in collision makes its edge invalid. Far from obstacles an edge costs
a few box tests; next to one it degrades to the discrete check.

Cost (measured 2026-12-15 on the returned paths of the motion benchmark's 47 blocked queries):
13.6 ms a path with FCL's exact distances, 5.9 ms with box and self-pair-table bounds only
(``exact=False``), against 2.7 ms for ``check_batch`` at 0.005 rad (before the self-pair
tables: 63, 15 and 5.3 ms). The bounds are loose for this scene: the Panda's joint radii sum
to ~4 m/rad at the hand, so a 0.05 rad segment needs ~10 cm of clearance, the hand and wrist
work next to the rack, and a triangle-BVH distance costs ~100 us. So ``plan_motion`` keeps the
discrete check; this is the sound continuous alternative, and the place to plug in tighter
bounds (per-link sphere covers, support-function bounds on GJK's witness direction as the
self-pair tables use).
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from tamp.geometry.collision import CollisionWorld

#: Subtracted from FCL's exact distances (m): its mesh-box distances come from GJK.
DISTANCE_TOLERANCE = 1e-4
#: A piece this short (rad, largest joint change) is checked at its ends, not cut further.
MIN_STEP = 0.005
#: Edges start as segments of at most this many rad per joint.
FIRST_STEP = 0.05


@dataclass
class _States:
    """Growing arrays of the states met so far: configurations, clearance lower bounds (with a
    flag where the bound is the exact clearance), part poses, and the edge each belongs to."""

    q: np.ndarray
    bound: np.ndarray
    exact: np.ndarray
    world: np.ndarray
    edge: np.ndarray
    checked: dict[int, bool] = field(default_factory=dict)  # state -> check_batch's verdict

    def add(self, q: np.ndarray, edge: np.ndarray, world: CollisionWorld) -> np.ndarray:
        """Append states (with their box bounds); returns their indices."""
        bound, poses = world.clearance_bounds(q)
        first = len(self.q)
        self.q = np.concatenate([self.q, q])
        self.bound = np.concatenate([self.bound, bound])
        self.exact = np.concatenate([self.exact, np.zeros(bound.shape, dtype=bool)])
        self.world = np.concatenate([self.world, poses])
        self.edge = np.concatenate([self.edge, edge])
        return np.arange(first, len(self.q))


@dataclass
class EdgeCertifier:
    """Certified edge checks against one :class:`CollisionWorld` (see the module docstring).

    Use :meth:`first_invalid_edge` (or :meth:`edges_free`) on a path's waypoints; it reads the
    world's current scene, so one certifier serves every ``set_scene`` of its world.
    """

    world: CollisionWorld
    min_step: float = MIN_STEP
    first_step: float = FIRST_STEP
    tolerance: float = DISTANCE_TOLERANCE
    exact: bool = True  # refine failing pairs with FCL's exact clearance before cutting segments

    def edges_free(self, path: np.ndarray) -> bool:
        return self.first_invalid_edge(path) is None

    def first_invalid_edge(self, path: np.ndarray) -> int | None:
        """Index ``i`` of the first edge ``path[i] -> path[i + 1]`` not proven free (it has a
        state the discrete check rejects), or None when every edge is certified free."""
        path = np.asarray(path, dtype=float)
        world = self.world
        dof = len(world.robot.arm_joints)
        if len(path) == 0:
            return None
        radii = world.pair_radii()
        counts = np.maximum(1, np.ceil(np.abs(np.diff(path, axis=0)).max(axis=1, initial=0) / self.first_step - 1e-9))
        counts = counts.astype(int)
        seg_edge = np.repeat(np.arange(len(path) - 1), counts)
        first = np.cumsum(counts) - counts
        t = (np.arange(len(seg_edge)) - first[seg_edge] + 1) / counts[seg_edge] if len(seg_edge) else np.zeros(0)
        q = np.concatenate([path[:1], path[seg_edge] + t[:, None] * (path[seg_edge + 1] - path[seg_edge])])
        n_pairs, n_parts = radii.shape[0], world._moving.frame.shape[0]
        st = _States(np.zeros((0, dof)), np.zeros((0, n_pairs)), np.zeros((0, n_pairs), dtype=bool),
                     np.zeros((0, n_parts, 4, 4)), np.zeros(0, dtype=np.int64))  # fmt: skip
        st.add(q, np.concatenate([[0], seg_edge]), world)
        seg_a = np.arange(len(seg_edge))
        seg_b = seg_a + 1
        worst = len(path) - 1  # the first invalid edge found so far (len(path) - 1: none)
        discrete: list[np.ndarray] = []
        while len(seg_a):
            keep = st.edge[seg_a] < worst
            seg_a, seg_b = seg_a[keep], seg_b[keep]
            need = np.abs(st.q[seg_b] - st.q[seg_a]) @ radii.T  # (S, P): relative motion bounds
            fail = st.bound[seg_a] + st.bound[seg_b] <= need
            bad = np.flatnonzero(fail.any(axis=1))
            if len(bad) == 0:
                break
            seg_a, seg_b, need, fail = seg_a[bad], seg_b[bad], need[bad], fail[bad]
            if self.exact:
                worst = self._refine(st, seg_a, seg_b, fail, worst)
                fail = st.bound[seg_a] + st.bound[seg_b] <= need
            still = fail.any(axis=1) & (st.edge[seg_a] < worst)
            seg_a, seg_b, need, fail = seg_a[still], seg_b[still], need[still], fail[still]
            length = np.abs(st.q[seg_b] - st.q[seg_a]).max(axis=1)
            short = length <= self.min_step * (1 + 1e-9)
            discrete += [seg_a[short], seg_b[short]]
            seg_a, seg_b, need, fail, length = seg_a[~short], seg_b[~short], need[~short], fail[~short], length[~short]
            if len(seg_a) == 0:
                break
            # Pieces: enough that the clearance found would certify each, at most min_step long.
            covered = np.where(fail, (st.bound[seg_a] + st.bound[seg_b]) / np.maximum(need, 1e-12), np.inf).min(axis=1)
            pieces = np.ceil(1.5 / np.maximum(covered, 1e-6))
            pieces = np.clip(pieces, 2, np.ceil(length / self.min_step - 1e-9)).astype(int)
            seg_a, seg_b = self._split(st, seg_a, seg_b, pieces)
        states = np.unique(np.concatenate(discrete)) if discrete else np.zeros(0, dtype=np.int64)
        states = states[st.edge[states] < worst]
        worst = self._check(st, states, worst)
        return None if worst >= len(path) - 1 else int(worst)

    def _refine(self, st: _States, seg_a: np.ndarray, seg_b: np.ndarray, fail: np.ndarray, worst: int) -> int:
        """Replace the failing pairs' box bounds at the segments' ends by exact clearances; a
        state some pair of which is in contact goes to the discrete check."""
        rows, cols = np.nonzero(fail)
        ends, cols = np.concatenate([seg_a[rows], seg_b[rows]]), np.concatenate([cols, cols])
        todo = np.unique(np.stack([ends, cols], axis=1), axis=0)
        todo = todo[~st.exact[todo[:, 0], todo[:, 1]]]
        touching = set()
        for n, k in todo.tolist():
            c = self.world.pair_clearance(st.world[n], k) - self.tolerance
            st.bound[n, k] = max(c, 0.0)
            st.exact[n, k] = True
            if c <= 0:
                touching.add(n)
        return self._check(st, np.array(sorted(touching), dtype=np.int64), worst)

    def _check(self, st: _States, states: np.ndarray, worst: int) -> int:
        """Discrete check of ``states`` (those not checked yet); the first edge with a rejected
        state, or ``worst`` when it comes earlier."""
        new = [n for n in states.tolist() if n not in st.checked]
        if new:
            ok = self.world.check_batch(st.q[new])
            st.checked.update(zip(new, ok.tolist()))
        rejected = [int(st.edge[n]) for n in states.tolist() if not st.checked[n]]
        return min([worst, *rejected])

    def _split(self, st: _States, seg_a: np.ndarray, seg_b: np.ndarray, pieces: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """Cut each segment into ``pieces`` equal ones; returns the new segments' ends."""
        owner = np.repeat(np.arange(len(seg_a)), pieces - 1)
        first = np.cumsum(pieces - 1) - (pieces - 1)
        t = ((np.arange(len(owner)) - first[owner] + 1) / pieces[owner])[:, None]
        a, b = st.q[seg_a[owner]], st.q[seg_b[owner]]
        new = st.add(a + t * (b - a), st.edge[seg_a[owner]], self.world)
        # Each segment's chain of states: its start, its new states, its end.
        starts, ends = [], []
        for s in range(len(seg_a)):
            chain = np.concatenate([[seg_a[s]], new[first[s] : first[s] + pieces[s] - 1], [seg_b[s]]])
            starts.append(chain[:-1])
            ends.append(chain[1:])
        return np.concatenate(starts), np.concatenate(ends)

