"""Training of the learned predicates: one PointNet per predicate, binary cross-entropy.

The data (:mod:`tamp.learned.predicates.data`) has a training split (scenes of one seed range) and
a held-out split (scenes of a disjoint range). Each predicate's network is trained for a
number of Adam steps on minibatches of its training instances (the positive class
weighted by the class ratio; each batch turned about the vertical by up to
:data:`AUGMENT_YAW` and jittered by :data:`AUGMENT_JITTER`), the learning rate decaying to
zero (cosine). Reported per predicate on the held-out split: accuracy, balanced accuracy (the mean
of the two classes' recalls) and the confusion matrix, at probability 0.5.
"""

from __future__ import annotations

import datetime
import math
import time
from dataclasses import asdict, dataclass, field
from pathlib import Path

import numpy as np
import torch

from tamp.errors import TampError
from tamp.learned.predicates.data import Split, load
from tamp.learned.predicates.model import LEARNED, PointNet, PredicateModel, inputs, save
from tamp.manifests import git_commit

BATCH = 128
LR = 2e-3
AUGMENT_YAW = 0.3  # rad
AUGMENT_JITTER = 0.002  # m
STEPS = 2000


@dataclass
class PredicateMetrics:
    """Held-out metrics of one predicate's classifier."""

    predicate: str
    train: int  # training instances
    train_positives: int
    held_out: int
    held_out_positives: int
    accuracy: float
    confusion: list[list[int]] = field(default_factory=list)  # [[TN, FP], [FN, TP]]: rows geometric, columns learned
    balanced_accuracy: float = float("nan")  # the mean of the two classes' recalls
    loss: float = float("nan")  # mean training loss over the last 100 steps
    seconds: float = 0.0

    def to_dict(self) -> dict:
        return asdict(self)


@dataclass
class TrainReport:
    out: Path
    metrics: dict[str, PredicateMetrics]
    bytes: int
    seconds: float


def _augment(x: torch.Tensor, gen: torch.Generator) -> torch.Tensor:
    """Turn each instance about the vertical by a random angle and jitter its points."""
    from tamp.learned.predicates.model import SCALE

    b = x.shape[0]
    angle = (torch.rand(b, generator=gen) * 2 - 1) * AUGMENT_YAW
    c, s = torch.cos(angle)[:, None], torch.sin(angle)[:, None]
    px, py = x[..., 0], x[..., 1]
    xyz = torch.stack([c * px - s * py, s * px + c * py, x[..., 2]], dim=-1)
    xyz = xyz + torch.randn(xyz.shape, generator=gen) * (AUGMENT_JITTER / SCALE)
    return torch.cat([xyz, x[..., 3:]], dim=-1)


def fit(net: PointNet, data: Split, steps: int, seed: int) -> float:
    """Train ``net`` on ``data``; the mean loss of the last 100 steps."""
    gen = torch.Generator().manual_seed(seed)
    x = inputs(data.points, data.segments)
    y = torch.as_tensor(data.label)
    positives = float(y.sum())
    pos_weight = torch.tensor((len(y) - positives) / max(positives, 1.0))
    bce = torch.nn.BCEWithLogitsLoss(pos_weight=pos_weight)
    opt = torch.optim.Adam(net.parameters(), lr=LR)
    schedule = torch.optim.lr_scheduler.LambdaLR(opt, lambda i: 0.5 * (1 + math.cos(math.pi * min(i, steps) / steps)))
    net.train()
    losses: list[float] = []
    order = torch.randperm(len(x), generator=gen)
    cursor = 0
    for _ in range(steps):
        if cursor + BATCH > len(order):
            order, cursor = torch.randperm(len(x), generator=gen), 0
        b = order[cursor:cursor + BATCH]
        cursor += BATCH
        loss = bce(net(_augment(x[b], gen)), y[b])
        opt.zero_grad()
        loss.backward()
        opt.step()
        schedule.step()
        losses.append(loss.item())
    net.eval()
    return float(np.mean(losses[-100:])) if losses else float("nan")


def balanced_accuracy(matrix: list[list[int]]) -> float:
    """The mean of the recall of the negatives and of the positives (nan without either class)."""
    (tn, fp), (fn, tp) = matrix
    if tn + fp == 0 or tp + fn == 0:
        return float("nan")
    return 0.5 * (tn / (tn + fp) + tp / (tp + fn))


def confusion(truth: np.ndarray, predicted: np.ndarray) -> list[list[int]]:
    """[[TN, FP], [FN, TP]]: rows the geometric label, columns the learned one."""
    t, p = np.asarray(truth).astype(bool), np.asarray(predicted).astype(bool)
    return [[int((~t & ~p).sum()), int((~t & p).sum())], [int((t & ~p).sum()), int((t & p).sum())]]


def held_out_metrics(learned, splits: dict) -> dict[str, "PredicateMetrics"]:
    """Accuracy and confusion of each of ``learned``'s predicates on ``splits["held_out"]``."""
    metrics = {}
    for name, split in splits["held_out"].items():
        accuracy, matrix = evaluate(learned.model(name), split)
        metrics[name] = PredicateMetrics(name, 0, 0, len(split), int(split.label.sum()), accuracy, matrix,
                                         balanced_accuracy(matrix))  # fmt: skip
    return metrics


def evaluate(model: PredicateModel, data: Split, chunk: int = 2048) -> tuple[float, list[list[int]]]:
    """Accuracy and confusion matrix of ``model`` on ``data`` (probability 0.5)."""
    if len(data) == 0:
        return float("nan"), [[0, 0], [0, 0]]
    probs = np.concatenate([model.probability(data.points[i:i + chunk], data.segments[i:i + chunk])
                            for i in range(0, len(data), chunk)])  # fmt: skip
    predicted = probs > 0.5
    truth = data.label > 0.5
    return float((predicted == truth).mean()), confusion(truth, predicted)


def _arity(name: str, domain_dirs: list[str | Path]) -> int:
    import tamp

    for d in domain_dirs:
        domain = tamp.load_domain(str(Path(d) / "domain.pddl"))
        if name in domain.predicates:
            return domain.predicates[name].arity
    raise TampError(f"predicate {name} is in no domain given")


def train_predicates(domain_dirs: list[str | Path], data: str | Path, out: str | Path, steps: int = STEPS,
                     seed: int = 0, threads: int = 1, command: str = "", log=None) -> TrainReport:  # fmt: skip
    """Train one classifier per predicate of the data in ``data`` and save them to ``out``."""
    torch.set_num_threads(threads)
    torch.manual_seed(seed)
    start = time.perf_counter()
    manifest, splits = load(data)
    train, held = splits["train"], splits["held_out"]
    if not train:
        raise TampError(f"{Path(data)}: no training instances")
    models: dict[str, PredicateModel] = {}
    metrics: dict[str, PredicateMetrics] = {}
    if log is not None:
        print(metrics_table({}), file=log, flush=True)
    for i, name in enumerate(n for n in LEARNED if n in train):
        begin = time.perf_counter()
        net = PointNet()
        loss = fit(net, train[name], steps, seed + i)
        model = PredicateModel(name, _arity(name, domain_dirs), net)
        models[name] = model
        held_data = held.get(name)
        accuracy, matrix = evaluate(model, held_data) if held_data is not None else (float("nan"), [[0, 0], [0, 0]])
        held_n = (len(held_data), int(held_data.label.sum())) if held_data is not None else (0, 0)
        metrics[name] = PredicateMetrics(name, len(train[name]), int(train[name].label.sum()), *held_n, accuracy,
                                         matrix, balanced_accuracy(matrix), round(loss, 5),
                                         round(time.perf_counter() - begin, 1))  # fmt: skip
        if log is not None:
            print(metrics_table({name: metrics[name]}).splitlines()[-1], file=log, flush=True)
    seconds = time.perf_counter() - start
    extra = {
        "command": command,
        "date": datetime.datetime.now(datetime.timezone.utc).isoformat(timespec="seconds"),
        "git_commit": git_commit(),
        "domains": [str(d) for d in domain_dirs],
        "data": str(data),
        "data_command": manifest.get("command", ""),
        "train_seeds": manifest.get("train_seeds", []),
        "held_out_seeds": manifest.get("held_out_seeds", []),
        "scene_sets": {split: sum(e["split"] == split for e in manifest["sets"]) for split in ("train", "held_out")},
        "instances": {split: {n: len(d) for n, d in splits[split].items()} for split in ("train", "held_out")},
        "data_seconds": manifest.get("seconds"),
        "cameras": manifest.get("cameras", {}),
        "steps": steps,
        "batch": BATCH,
        "lr": LR,
        "seed": seed,
        "threads": threads,
        "train_seconds": round(seconds, 1),
        "metrics": {n: m.to_dict() for n, m in metrics.items()},
    }
    size = save(out, models, extra)
    return TrainReport(Path(out), metrics, size, seconds)


def metrics_table(metrics: dict[str, PredicateMetrics], train: bool = True) -> str:
    """A plain-text table of held-out metrics (confusion: TN FP / FN TP, rows geometric, columns learned);
    ``train``: with the training columns (instances, positives, loss, seconds)."""
    head = f"{'predicate':<9} " + (f"{'train':>6} {'(pos)':>6} " if train else "")
    head += f"{'held':>6} {'(pos)':>6} {'accuracy':>8} {'balanced':>8}  {'TN':>6} {'FP':>5} {'FN':>5} {'TP':>6}"
    rows = [head + (f" {'loss':>7} {'s':>6}" if train else "")]
    for m in metrics.values():
        (tn, fp), (fn, tp) = m.confusion
        row = f"{m.predicate:<9} " + (f"{m.train:>6} {m.train_positives:>6} " if train else "")
        row += (f"{m.held_out:>6} {m.held_out_positives:>6} {m.accuracy:>8.4f} {m.balanced_accuracy:>8.4f}  "
                f"{tn:>6} {fp:>5} {fn:>5} {tp:>6}")  # fmt: skip
        rows.append(row + (f" {m.loss:>7.4f} {m.seconds:>6.1f}" if train else ""))
    return "\n".join(rows)
