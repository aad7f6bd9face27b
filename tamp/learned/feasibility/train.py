"""Training: one MLP per skill with binary cross-entropy, a held-out split of scenes, accuracy and ROC AUC."""

from __future__ import annotations

import sys
import time
from pathlib import Path
from typing import Any

import numpy as np
import torch
from torch import nn

from tamp.learned.feasibility.data import Dataset, generate, stderr_progress
from tamp.learned.feasibility.features import feature_names
from tamp.learned.feasibility.model import FeasibilityModel, SkillModel, mlp


def roc_auc(labels, scores) -> float | None:
    """Area under the ROC curve (Mann-Whitney U with average ranks for ties); None with one class.

    1.0: every positive scores above every negative; 0.0: the reverse; 0.5: no separation.
    """
    y = np.asarray(labels, dtype=float).ravel()
    s = np.asarray(scores, dtype=float).ravel()
    pos, neg = int((y == 1).sum()), int((y == 0).sum())
    if pos == 0 or neg == 0:
        return None
    order = np.argsort(s, kind="mergesort")
    ranks = np.empty(len(s), dtype=float)
    sorted_s = s[order]
    i = 0
    while i < len(s):  # average ranks (1-based) over runs of tied scores
        j = i
        while j + 1 < len(s) and sorted_s[j + 1] == sorted_s[i]:
            j += 1
        ranks[order[i : j + 1]] = (i + j) / 2 + 1
        i = j + 1
    u = ranks[y == 1].sum() - pos * (pos + 1) / 2
    return float(u / (pos * neg))


def split(groups: np.ndarray, test_fraction: float, rng: np.random.Generator) -> tuple[np.ndarray, np.ndarray]:
    """Train and test indices with whole scenes held out (so the test scenes are unseen)."""
    unique = np.unique(groups)
    rng.shuffle(unique)
    n_test = max(1, int(round(len(unique) * test_fraction))) if len(unique) > 1 else 0
    test_groups = set(unique[:n_test].tolist())
    is_test = np.asarray([g in test_groups for g in groups])
    if is_test.sum() < 2 or (~is_test).sum() < 2:  # too few scenes: split examples instead
        perm = rng.permutation(len(groups))
        k = max(1, int(round(len(groups) * test_fraction)))
        is_test = np.zeros(len(groups), dtype=bool)
        is_test[perm[:k]] = True
    return np.flatnonzero(~is_test), np.flatnonzero(is_test)


def fit(x: np.ndarray, y: np.ndarray, epochs: int, seed: int, hidden: int = 64, lr: float = 3e-3) -> tuple[nn.Module, np.ndarray, np.ndarray]:
    """A trained MLP (full-batch Adam, BCE with positives re-weighted to balance the classes)."""
    torch.manual_seed(seed)
    mean = x.mean(axis=0)
    std = x.std(axis=0)
    std = np.where(std < 1e-6, 1.0, std).astype(np.float32)
    xt = torch.from_numpy(((x - mean) / std).astype(np.float32))
    yt = torch.from_numpy(y.astype(np.float32))
    net = mlp(x.shape[1], hidden)
    pos = float(y.sum())
    weight = torch.tensor(min(max((len(y) - pos) / max(pos, 1.0), 0.1), 10.0))
    loss_fn = nn.BCEWithLogitsLoss(pos_weight=weight)
    opt = torch.optim.Adam(net.parameters(), lr=lr, weight_decay=1e-4)
    for _ in range(epochs):
        opt.zero_grad()
        loss = loss_fn(net(xt).squeeze(-1), yt)
        loss.backward()
        opt.step()
    net.eval()
    return net, mean.astype(np.float32), std


def train(data: Dataset, epochs: int = 300, seed: int = 0, test_fraction: float = 0.2, hidden: int = 64) -> tuple[FeasibilityModel, dict]:
    """Train every skill's model on ``data``; the metrics per skill are measured on held-out scenes."""
    torch.set_num_threads(max(1, min(2, torch.get_num_threads())))
    rng = np.random.default_rng(seed)
    skills: dict[str, SkillModel] = {}
    metrics: dict[str, dict[str, Any]] = {}
    for skill in data.skills():
        x, y, groups = data.arrays(skill)
        names = feature_names(skill, data.arity[skill], data.params.get(skill))
        tr, te = split(groups, test_fraction, rng)
        entry: dict[str, Any] = {
            "examples": int(len(y)),
            "feasible": int(y.sum()),
            "train": int(len(tr)),
            "test": int(len(te)),
        }
        if len(np.unique(y[tr])) < 2:  # one class only: a constant model, flagged
            constant = float(y[tr].mean()) if len(tr) else 0.5
            mean, std = x.mean(axis=0).astype(np.float32), np.ones(x.shape[1], dtype=np.float32)
            model = SkillModel(mlp(x.shape[1], hidden), mean, std, names, hidden, constant)
            entry["note"] = "training data has one class only: constant prediction"
        else:
            net, mean, std = fit(x[tr], y[tr], epochs, seed, hidden)
            model = SkillModel(net, mean, std, names, hidden)
        skills[skill] = model
        if len(te):
            p = model.probabilities(x[te])
            entry["accuracy"] = round(float(((p >= 0.5) == (y[te] == 1)).mean()), 4)
            majority = max(y[te].mean(), 1 - y[te].mean())
            entry["majority_baseline"] = round(float(majority), 4)
            auc = roc_auc(y[te], p)
            entry["auc"] = None if auc is None else round(auc, 4)
            entry["train_accuracy"] = round(float(((model.probabilities(x[tr]) >= 0.5) == (y[tr] == 1)).mean()), 4)
        metrics[skill] = entry
    model = FeasibilityModel(skills, seed=seed)
    return model, metrics


def train_domain(
    domain_dir: str | Path,
    samples: int = 300,
    seed: int = 0,
    epochs: int = 300,
    out: str | Path | None = None,
    progress: bool = True,
) -> tuple[FeasibilityModel, dict, Path]:
    """Generate data for a domain folder, train, save to ``out`` (default ``DOMAIN_DIR/feasibility``)."""
    start = time.perf_counter()
    data = generate(domain_dir, samples=samples, seed=seed, progress=stderr_progress("data") if progress else None)
    if not data.examples:
        from tamp.errors import TampError

        raise TampError(f"{domain_dir}: no skill could be checked (no geometric skill applicable in any scene)")
    if progress:
        print(f"data: {len(data.examples)} examples in {data.seconds:.1f} s; training {len(data.skills())} models", file=sys.stderr)
    model, metrics = train(data, epochs=epochs, seed=seed)
    target = Path(out) if out is not None else Path(domain_dir) / "feasibility"
    model.metadata = {
        "domain_dir": str(domain_dir),
        "seed": seed,
        "samples": len(data.examples),
        "epochs": epochs,
        "data_seconds": round(data.seconds, 2),
        "seconds": round(time.perf_counter() - start, 2),
        "problems": sorted({e.problem for e in data.examples}),
        "skills": {k: {"metrics": v} for k, v in metrics.items()},
    }
    model.save(target)
    return model, metrics, target


def metrics_table(metrics: dict) -> str:
    head = f"{'skill':<10} {'examples':>8} {'feasible':>8} {'test':>5} {'accuracy':>8} {'majority':>8} {'AUC':>6}"
    lines = [head, "-" * len(head)]
    for skill, m in metrics.items():
        acc = m.get("accuracy")
        auc = m.get("auc")
        maj = m.get("majority_baseline")
        lines.append(
            f"{skill:<10} {m['examples']:>8} {m['feasible']:>8} {m['test']:>5} "
            f"{'-' if acc is None else f'{acc:.3f}':>8} {'-' if maj is None else f'{maj:.3f}':>8} "
            f"{'-' if auc is None else f'{auc:.3f}':>6}" + (f"  ({m['note']})" if "note" in m else "")
        )
    return "\n".join(lines)
