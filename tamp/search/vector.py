"""Numpy views of a ground task: states as rows of uint64 words, whole-frontier successor generation.

Breadth-first search expands a frontier chunk per call: the chunk is transposed into one
boolean plane per fact, an operator's applicability is an AND of its precondition planes,
and duplicate detection sorts 64-bit row hashes (verified against the rows themselves, so a
hash collision can never merge two states).
"""

from __future__ import annotations

import numpy as np

from tamp.grounding.task import GroundTask

_WORD = 64
_M1 = np.uint64(0xBF58476D1CE4E5B9)
_M2 = np.uint64(0x94D049BB133111EB)


def pack(value: int, words: int) -> np.ndarray:
    """An integer bitset as ``words`` little-endian uint64 words."""
    return np.array([(value >> (_WORD * k)) & 0xFFFFFFFFFFFFFFFF for k in range(words)], dtype=np.uint64)


class VectorTask:
    """Operator masks of a :class:`GroundTask` as ``(operators, words)`` uint64 arrays."""

    def __init__(self, task: GroundTask) -> None:
        self.task = task
        self.words = w = max(1, -(-task.num_facts // _WORD))
        ops = task.ops
        self.add = np.array([pack(op.add_mask, w) for op in ops], dtype=np.uint64).reshape(len(ops), w)
        self.delete_inv = ~np.array([pack(op.del_mask, w) for op in ops], dtype=np.uint64).reshape(len(ops), w)
        self.goal_pos = np.array([pack(g.pos_mask, w) for g in task.goals], dtype=np.uint64).reshape(-1, w)
        self.goal_neg = np.array([pack(g.neg_mask, w) for g in task.goals], dtype=np.uint64).reshape(-1, w)
        self._index_operators()
        # States per chunk: enough to amortise the per-operator loop, planes kept under ~64 MB.
        self.chunk = int(max(16384, min(64 * len(ops), (1 << 26) // max(1, task.num_facts))))

    def _index_operators(self) -> None:
        """Per operator, its precondition facts as index arrays (padded to a table for pruning)."""
        ops, f = self.task.ops, self.task.num_facts
        self.op_pre = [np.array(op.pre.pos, dtype=np.intp) for op in ops]
        self.op_neg = [np.array(op.pre.neg, dtype=np.intp) for op in ops]
        width = max((len(op.pre.pos) for op in ops), default=0)
        # Index ``f`` is a sentinel column that is always "present".
        self.pre_table = np.array([list(op.pre.pos) + [f] * (width - len(op.pre.pos)) for op in ops], dtype=np.intp)
        self.pre_table = self.pre_table.reshape(len(ops), width)

    def init_row(self) -> np.ndarray:
        return pack(self.task.init, self.words)[None, :]

    def successors(self, states: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """All ``(successor rows, parent row index, operator index)``, by parent then operator.

        The rows are transposed into one boolean plane per fact, so an operator's
        applicability over the whole chunk is an AND of a few planes; operators whose
        precondition facts hold in no state of the chunk are skipped without a look.
        """
        n, f = len(states), self.task.num_facts
        planes = np.unpackbits(np.ascontiguousarray(states.view(np.uint8).T), axis=0, bitorder="little")[:f]
        planes = planes.view(bool)
        present = np.append(planes.any(axis=1), True)
        rows, parents, ops = [], [], []
        for o in np.flatnonzero(present[self.pre_table].all(axis=1)):
            pre, neg = self.op_pre[o], self.op_neg[o]
            ok = planes[pre[0]] if len(pre) == 1 else np.logical_and.reduce(planes[pre], axis=0) if len(pre) else None
            if len(neg):
                free = ~np.logical_or.reduce(planes[neg], axis=0)
                ok = free if ok is None else ok & free
            idx = np.arange(n) if ok is None else np.flatnonzero(ok)
            if not len(idx):
                continue
            before = states[idx]
            after = before & self.delete_inv[o]
            after |= self.add[o]
            if self.task.ops[o].conditional:
                after = self._conditional(before, after, o)
            rows.append(after), parents.append(idx), ops.append(np.full(len(idx), o, dtype=np.intp))
        if not rows:
            return np.empty((0, self.words), dtype=np.uint64), np.empty(0, dtype=np.intp), np.empty(0, dtype=np.intp)
        parent, op = np.concatenate(parents), np.concatenate(ops)
        # Parent-major, then operator order: the order of GroundTask.successors, so every
        # search breaks ties between equally short plans the same way.
        order = np.argsort(parent * len(self.task.ops) + op)
        return np.concatenate(rows)[order], parent[order], op[order]

    def _conditional(self, before: np.ndarray, after: np.ndarray, index: int) -> np.ndarray:
        w = self.words
        add = np.zeros((len(before), w), dtype=np.uint64)
        delete = np.zeros_like(add)
        for ce in self.task.ops[index].conditional:
            pos, neg = pack(ce.condition.pos_mask, w), pack(ce.condition.neg_mask, w)
            fires = covers(before, pos) & disjoint(before, neg)
            add[fires] |= pack(ce.add_mask, w)
            delete[fires] |= pack(ce.del_mask, w)
        return (after & ~delete) | add

    def goal_mask(self, states: np.ndarray) -> np.ndarray:
        """Which rows satisfy some goal conjunction."""
        out = np.zeros(len(states), dtype=bool)
        for pos, neg in zip(self.goal_pos, self.goal_neg):
            out |= covers(states, pos) & disjoint(states, neg)
        return out


def covers(rows: np.ndarray, masks: np.ndarray) -> np.ndarray:
    """Per row: every bit of the mask is set. Word by word: faster than a reduce over few words."""
    masks = np.broadcast_to(masks, rows.shape)
    out = (rows[:, 0] & masks[:, 0]) == masks[:, 0]
    for k in range(1, rows.shape[1]):
        out &= (rows[:, k] & masks[:, k]) == masks[:, k]
    return out


def disjoint(rows: np.ndarray, masks: np.ndarray) -> np.ndarray:
    """Per row: no bit of the mask is set."""
    masks = np.broadcast_to(masks, rows.shape)
    out = (rows[:, 0] & masks[:, 0]) == 0
    for k in range(1, rows.shape[1]):
        out &= (rows[:, k] & masks[:, k]) == 0
    return out


def row_hash(rows: np.ndarray) -> np.ndarray:
    """A 64-bit hash per row; the identity for one-word states."""
    if rows.shape[1] == 1:
        return rows[:, 0].copy()
    with np.errstate(over="ignore"):
        h = rows[:, 0] * _M1
        for k in range(1, rows.shape[1]):
            h ^= rows[:, k]
            h ^= h >> np.uint64(31)
            h *= _M2
        h ^= h >> np.uint64(29)
    return h


class StateSet:
    """A set of state rows kept sorted by hash; exact membership (rows are compared)."""

    def __init__(self, words: int) -> None:
        self.keys = np.empty(0, dtype=np.uint64)
        self.rows = np.empty((0, words), dtype=np.uint64)

    def __len__(self) -> int:
        return len(self.keys)

    @property
    def nbytes(self) -> int:
        return self.keys.nbytes + self.rows.nbytes

    def insert_new(self, rows: np.ndarray) -> np.ndarray:
        """Insert the rows not yet in the set; return their indices (first occurrences, ascending)."""
        if not len(rows):
            return np.empty(0, dtype=np.intp)
        h = row_hash(rows)
        order = np.argsort(h)  # not stable: the earliest of each run is taken below
        hs = h[order]
        first = np.empty(len(hs), dtype=bool)
        first[0] = True
        np.not_equal(hs[1:], hs[:-1], out=first[1:])
        starts = np.flatnonzero(first)
        if rows.shape[1] > 1:
            dup = np.flatnonzero(~first)
            head = order[starts[np.cumsum(first)[dup] - 1]]
            if not np.array_equal(rows[order[dup]], rows[head]):  # two states share a hash
                return self._insert_new_exact(rows, h)
        candidates = np.minimum.reduceat(order, starts)
        keys = hs[starts]
        at = np.searchsorted(self.keys, keys)
        new = ~self._found(at, keys, rows[candidates])
        self._insert(at[new], keys[new], rows[candidates[new]])
        return np.sort(candidates[new])

    def _found(self, at: np.ndarray, keys: np.ndarray, rows: np.ndarray) -> np.ndarray:
        """Membership of hash-sorted ``keys`` (with their rows), given their insertion points."""
        if not len(self.keys):
            return np.zeros(len(keys), dtype=bool)
        clipped = np.minimum(at, len(self.keys) - 1)
        hit = self.keys[clipped] == keys
        if rows.shape[1] > 1 and hit.any():
            same = np.all(self.rows[clipped] == rows, axis=1)
            for i in np.flatnonzero(hit & ~same):  # a true 64-bit hash collision: scan its run
                end = np.searchsorted(self.keys, keys[i], side="right")
                same[i] = any(np.array_equal(self.rows[k], rows[i]) for k in range(at[i], end))
            hit &= same
        return hit

    def _insert(self, at: np.ndarray, keys: np.ndarray, rows: np.ndarray) -> None:
        self.keys = np.insert(self.keys, at, keys)
        if rows.shape[1] > 1:  # one-word keys are the states themselves
            self.rows = np.insert(self.rows, at, rows, axis=0)

    def _insert_new_exact(self, rows: np.ndarray, h: np.ndarray) -> np.ndarray:
        """The slow path for a hash collision inside one batch: rows compared as bytes."""
        at = np.searchsorted(self.keys, h)
        found = self._found(at, h, rows)
        seen: set[bytes] = set()
        keep = []
        for i, row in enumerate(rows):
            key = row.tobytes()
            if key not in seen and not found[i]:
                seen.add(key)
                keep.append(i)
        new = np.array(keep, dtype=np.intp)
        order = new[np.argsort(h[new], kind="stable")]
        self._insert(np.searchsorted(self.keys, h[order]), h[order], rows[order])
        return new
