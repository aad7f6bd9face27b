"""Numpy views of a ground task: states as rows of uint64 words, whole-frontier successor generation.

Breadth-first search expands a whole layer per call: applicability of every operator in
every state is one broadcast comparison, and duplicate detection sorts 64-bit row hashes
(verified against the rows themselves, so a hash collision can never merge two states).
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


def unpack(row: np.ndarray) -> int:
    return sum(int(w) << (_WORD * k) for k, w in enumerate(row))


class VectorTask:
    """Operator masks of a :class:`GroundTask` as ``(operators, words)`` uint64 arrays."""

    def __init__(self, task: GroundTask) -> None:
        self.task = task
        self.words = w = max(1, -(-task.num_facts // _WORD))
        ops = task.ops
        self.pre = np.array([pack(op.pre.pos_mask, w) for op in ops], dtype=np.uint64).reshape(len(ops), w)
        self.neg = np.array([pack(op.pre.neg_mask, w) for op in ops], dtype=np.uint64).reshape(len(ops), w)
        self.add = np.array([pack(op.add_mask, w) for op in ops], dtype=np.uint64).reshape(len(ops), w)
        self.delete_inv = ~np.array([pack(op.del_mask, w) for op in ops], dtype=np.uint64).reshape(len(ops), w)
        self.has_neg = bool(self.neg.any())
        self.conditional = [i for i, op in enumerate(ops) if op.conditional]
        self.goal_pos = np.array([pack(g.pos_mask, w) for g in task.goals], dtype=np.uint64).reshape(-1, w)
        self.goal_neg = np.array([pack(g.neg_mask, w) for g in task.goals], dtype=np.uint64).reshape(-1, w)
        self._index_operators()
        self.chunk = 16384

    def _index_operators(self) -> None:
        """Key each operator by one precondition fact, the one fewest operators share.

        A state then only tries the operators keyed by its true facts: a few dozen
        candidates instead of all operators.
        """
        ops = self.task.ops
        uses = np.zeros(max(1, self.task.num_facts), dtype=np.int64)
        for op in ops:
            uses[list(op.pre.pos)] += 1
        keyed: list[list[int]] = [[] for _ in range(self.task.num_facts)]
        self.unkeyed = np.array([i for i, op in enumerate(ops) if not op.pre.pos], dtype=np.intp)
        for i, op in enumerate(ops):
            if op.pre.pos:
                keyed[min(op.pre.pos, key=lambda f: (uses[f], f))].append(i)
        self.key_count = np.array([len(k) for k in keyed], dtype=np.intp)
        self.key_start = np.concatenate(([0], np.cumsum(self.key_count)[:-1])).astype(np.intp)
        self.key_ops = np.array([i for k in keyed for i in k], dtype=np.intp)

    def init_row(self) -> np.ndarray:
        return pack(self.task.init, self.words)[None, :]

    def successors(self, states: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """All ``(successor rows, parent row index, operator index)``, ordered by parent then operator."""
        parent, op = self._candidates(states)
        pre = self.pre[op]
        ok = np.all((states[parent] & pre) == pre, axis=1)
        if self.has_neg:
            ok &= ~np.any(states[parent] & self.neg[op], axis=1)
        parent, op = parent[ok], op[ok]
        order = np.argsort(parent * len(self.pre) + op, kind="stable")
        parent, op = parent[order], op[order]
        succ = (states[parent] & self.delete_inv[op]) | self.add[op]
        for index in self.conditional:
            sel = np.flatnonzero(op == index)
            if len(sel):
                succ[sel] = self._conditional(states[parent[sel]], succ[sel], index)
        return succ, parent, op

    def _candidates(self, states: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """(state, operator) pairs whose key fact holds in the state."""
        n, f = len(states), self.task.num_facts
        truth = np.unpackbits(states.view(np.uint8), axis=1, bitorder="little")[:, :f]
        state, fact = np.nonzero(truth)
        counts = self.key_count[fact]
        total = int(counts.sum())
        ends = np.cumsum(counts)
        offset = np.arange(total) - np.repeat(ends - counts, counts)
        op = self.key_ops[np.repeat(self.key_start[fact], counts) + offset]
        state = np.repeat(state, counts)
        if len(self.unkeyed):
            state = np.concatenate((state, np.repeat(np.arange(n), len(self.unkeyed))))
            op = np.concatenate((op, np.tile(self.unkeyed, n)))
        return state, op

    def _conditional(self, before: np.ndarray, after: np.ndarray, index: int) -> np.ndarray:
        w = self.words
        add = np.zeros((len(before), w), dtype=np.uint64)
        delete = np.zeros_like(add)
        for ce in self.task.ops[index].conditional:
            pos, neg = pack(ce.condition.pos_mask, w), pack(ce.condition.neg_mask, w)
            fires = np.all((before & pos) == pos, axis=1) & ~np.any(before & neg, axis=1)
            add[fires] |= pack(ce.add_mask, w)
            delete[fires] |= pack(ce.del_mask, w)
        return (after & ~delete) | add

    def goal_mask(self, states: np.ndarray) -> np.ndarray:
        """Which rows satisfy some goal conjunction."""
        out = np.zeros(len(states), dtype=bool)
        for pos, neg in zip(self.goal_pos, self.goal_neg):
            out |= np.all((states & pos) == pos, axis=1) & ~np.any(states & neg, axis=1)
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

    def unique_new(self, rows: np.ndarray) -> np.ndarray:
        """Indices (ascending) of the first occurrence of each row not already in the set."""
        if not len(rows):
            return np.empty(0, dtype=np.intp)
        h = row_hash(rows)
        order = np.argsort(h, kind="stable")
        hs = h[order]
        first = np.empty(len(hs), dtype=bool)
        first[0] = True
        np.not_equal(hs[1:], hs[:-1], out=first[1:])
        if rows.shape[1] > 1:
            group_head = order[np.maximum.accumulate(np.where(first, np.arange(len(hs)), 0))]
            if not np.array_equal(rows[order], rows[group_head]):
                return self._unique_new_exact(rows)
        candidates = order[first]
        found = self._contains(h[candidates], rows[candidates])
        return np.sort(candidates[~found])

    def _contains(self, keys: np.ndarray, rows: np.ndarray) -> np.ndarray:
        if not len(self.keys):
            return np.zeros(len(keys), dtype=bool)
        pos = np.searchsorted(self.keys, keys)
        clipped = np.minimum(pos, len(self.keys) - 1)
        hit = self.keys[clipped] == keys
        if rows.shape[1] > 1 and hit.any():
            same = np.all(self.rows[clipped] == rows, axis=1)
            for i in np.flatnonzero(hit & ~same):  # a true 64-bit hash collision: scan its run
                j, end = pos[i], np.searchsorted(self.keys, keys[i], side="right")
                same[i] = any(np.array_equal(self.rows[k], rows[i]) for k in range(j, end))
            hit &= same
        return hit

    def _unique_new_exact(self, rows: np.ndarray) -> np.ndarray:
        seen: set[bytes] = set()
        keep = []
        h = row_hash(rows)
        found = self._contains(h, rows)
        for i, row in enumerate(rows):
            key = row.tobytes()
            if key not in seen and not found[i]:
                seen.add(key)
                keep.append(i)
        return np.array(keep, dtype=np.intp)

    def add(self, rows: np.ndarray) -> None:
        """Insert rows known to be new and distinct."""
        h = row_hash(rows)
        order = np.argsort(h, kind="stable")
        keys, rows = h[order], rows[order]
        at = np.searchsorted(self.keys, keys)
        self.keys = np.insert(self.keys, at, keys)
        if rows.shape[1] > 1:  # one-word keys are the states themselves
            self.rows = np.insert(self.rows, at, rows, axis=0)
