"""Softmax over option scores, shared by the decoders and the planners (no imports from
:mod:`tamp.llm.planners`, so any module may use it)."""

from __future__ import annotations

import math


def softmax(values: list[float]) -> list[float]:
    """Probabilities of ``values``; non-finite values get (almost) none."""
    if not values:
        return []
    finite = [v if math.isfinite(v) else -1e30 for v in values]
    top = max(finite)
    exps = [math.exp(v - top) for v in finite]
    total = sum(exps) or 1.0
    return [e / total for e in exps]


def log_softmax(values: list[float]) -> list[float]:
    """log of :func:`softmax` (``-inf`` stays ``-inf``)."""
    finite = [v for v in values if math.isfinite(v)]
    if not finite:
        return [-math.inf] * len(values)
    top = max(finite)
    log_total = top + math.log(sum(math.exp(v - top) for v in finite))
    return [v - log_total if math.isfinite(v) else -math.inf for v in values]
