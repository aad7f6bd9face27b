"""A light PointNet per predicate: segmented points of a ground atom's arguments -> logit that it holds.

Input (:func:`instance`): the points of the atom's arguments seen by the cameras
(:mod:`tamp.learned.predicates.clouds`), expressed relative to the centroid of the first argument's
points (in units of :data:`SCALE`), each with a one-hot segment channel: which argument it
belongs to (first, second) or the robot (hand). Every predicate gets the same layout,
:data:`SLOTS` points per segment: ``inhand(a)`` fills the second argument's slots as an
absent segment, ``on``/``under`` see the hand too (a held box rests on nothing). The second
argument and the hand are cropped to a box :data:`CROP` around the first's centroid (a
table is 1.6 m wide; only the part of it around the box tells whether the box rests on it).
An absent segment (not seen, or nothing in the crop) is filled with copies of the first
argument's points, which change nothing after a max-pool; an unseen first argument gives
all-zero points and no segment channel (the network's answer for "nothing seen").

Network (:class:`PointNet`): a shared per-point MLP 6 -> 32 -> 64 -> 128, a max-pool over
points, a head 128 -> 64 -> 1. One network per predicate rather than one with a predicate
embedding: the predicates differ in which segments carry the evidence, a checkpoint of one
can be retrained or replaced alone, and each is ~19k parameters (~80 KB).

A checkpoint folder holds ``predicates.json`` (predicates, arities, the input layout with
the cameras it was rendered by, network widths), ``training.json`` (the command that
regenerates it, data sizes, seeds, held-out metrics, date, git commit) and one
``<predicate>.pt`` per predicate (its state dict, name, arity and input layout; loaded with
``weights_only=True``). Loading checks that they agree with each other and with this
version's layout and raises a :class:`~tamp.errors.TampError` naming the file and the
mismatch otherwise.
"""

from __future__ import annotations

import json
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np
import torch

from tamp.errors import TampError
from tamp.manifests import load_checkpoint, read_manifest

METADATA = "predicates.json"
TRAINING = "training.json"  # the command, data, seeds, metrics, date and commit of the run that made a checkpoint
FORMAT = 1
LEARNED = ("on", "inhand", "under")  # the predicates that have a learned classifier, when a domain uses them
SEGMENTS = ("first", "second", "hand")
SLOTS = (64, 96, 64)  # points per segment
POINTS = sum(SLOTS)
CHANNELS = 3 + len(SEGMENTS)  # xyz + one-hot segment
SCALE = 0.1  # m: one unit of the relative coordinates
CROP = (0.15, 0.15, 0.15, 0.25)  # m: second argument and hand within +-x, +-y, below, above the first's centroid
WIDTHS = (32, 64, 128)
HEAD = 64


def layout() -> dict:
    """The input layout a checkpoint records (and must match to load): points, segments, crop, cameras."""
    from tamp.learned.predicates.clouds import cameras

    return {"points": POINTS, "channels": CHANNELS, "slots": list(SLOTS), "segments": list(SEGMENTS),
            "scale": SCALE, "crop": list(CROP), "cameras": cameras()}  # fmt: skip


def layout_mismatch(recorded: dict | None) -> str | None:
    """How ``recorded`` differs from this version's :func:`layout` (None: it does not)."""
    current = layout()
    if not isinstance(recorded, dict):
        return "no input layout recorded"
    keys = [k for k in current if recorded.get(k) != current[k]]
    if not keys:
        return None
    shown = lambda v: json.dumps(v) if len(json.dumps(v)) <= 60 else "other values"  # noqa: E731
    return "input layout differs: " + "; ".join(f"{k} {shown(recorded.get(k))}, this version's {shown(current[k])}"
                                                for k in keys)  # fmt: skip


def _take(points: np.ndarray, n: int, rng: np.random.Generator) -> np.ndarray:
    return points[rng.choice(len(points), n, replace=len(points) < n)]


def instance(clouds: dict[str, np.ndarray], args: tuple[str, ...], hand: str,
             rng: np.random.Generator) -> tuple[np.ndarray, np.ndarray]:  # fmt: skip
    """(POINTS, 3) relative coordinates and (POINTS,) segment index (-1: none) of one ground atom.

    ``clouds``: world points per body name (and ``hand`` for the robot); ``args``: the atom's
    arguments (one or two)."""
    first = clouds.get(args[0], np.zeros((0, 3), np.float32))
    if len(first) == 0:
        return np.zeros((POINTS, 3), np.float32), np.full(POINTS, -1, np.int8)
    centre = first.mean(axis=0)
    x, y, below, above = CROP
    parts, segments = [], []
    sources = [first, clouds.get(args[1]) if len(args) > 1 else None, clouds.get(hand)]
    for index, (points, n) in enumerate(zip(sources, SLOTS)):
        if points is not None and index > 0 and len(points):
            d = points - centre
            points = points[(np.abs(d[:, 0]) <= x) & (np.abs(d[:, 1]) <= y) & (d[:, 2] >= -below) & (d[:, 2] <= above)]
        if points is None or len(points) == 0:
            parts.append(_take(first, n, rng))
            segments.append(np.zeros(n, np.int8))  # copies of the first argument's points
        else:
            parts.append(_take(points, n, rng))
            segments.append(np.full(n, index, np.int8))
    return ((np.concatenate(parts) - centre) / SCALE).astype(np.float32), np.concatenate(segments)


def inputs(points: np.ndarray, segments: np.ndarray) -> torch.Tensor:
    """(B, POINTS, CHANNELS) network input from (B, POINTS, 3) points and (B, POINTS) segments."""
    points = torch.as_tensor(np.asarray(points, dtype=np.float32))
    segments = torch.as_tensor(np.asarray(segments, dtype=np.int64))
    onehot = torch.nn.functional.one_hot(segments.clamp(min=0), len(SEGMENTS)).float()
    onehot = onehot * (segments >= 0).unsqueeze(-1).float()
    return torch.cat([points, onehot], dim=-1)


class PointNet(torch.nn.Module):
    """Shared per-point MLP, max-pool over the points, MLP head: one logit per point set."""

    def __init__(self, channels: int = CHANNELS, widths: tuple[int, ...] = WIDTHS, head: int = HEAD) -> None:
        super().__init__()
        layers: list[torch.nn.Module] = []
        last = channels
        for width in widths:
            layers += [torch.nn.Linear(last, width), torch.nn.ReLU()]
            last = width
        self.point = torch.nn.Sequential(*layers)
        self.head = torch.nn.Sequential(torch.nn.Linear(last, head), torch.nn.ReLU(), torch.nn.Linear(head, 1))

    def forward(self, x: torch.Tensor) -> torch.Tensor:  # (B, N, C) -> (B,)
        return self.head(self.point(x).max(dim=1).values)[:, 0]


@dataclass
class PredicateModel:
    """One predicate's network and the arity it was trained for."""

    predicate: str
    arity: int
    net: PointNet

    def probability(self, points: np.ndarray, segments: np.ndarray) -> np.ndarray:
        """P(the atom holds) per instance ((B, POINTS, 3) points, (B, POINTS) segments)."""
        x = inputs(points, segments)
        if x.shape[1:] != (POINTS, CHANNELS):
            raise TampError(f"predicate {self.predicate}: input of shape {tuple(x.shape[1:])}, "
                            f"the model takes ({POINTS}, {CHANNELS})")  # fmt: skip
        with torch.no_grad():
            return torch.sigmoid(self.net(x)).numpy()


def save(root: str | Path, models: dict[str, PredicateModel], extra: dict | None = None) -> int:
    """Write ``models`` to ``root`` (and ``extra``, the training record, as ``training.json``); the bytes written."""
    root = Path(root)
    root.mkdir(parents=True, exist_ok=True)
    entries = {}
    for name, m in models.items():
        file = f"{name}.pt"
        torch.save({"predicate": name, "arity": m.arity, "layout": layout(), "state": m.net.state_dict()}, root / file)
        entries[name] = {"checkpoint": file, "arity": m.arity}
    meta = {"format": FORMAT, "layout": layout(), "widths": list(WIDTHS), "head": HEAD, "predicates": entries}
    (root / METADATA).write_text(json.dumps(meta, indent=1) + "\n")
    files = [root / e["checkpoint"] for e in entries.values()] + [root / METADATA]
    if extra is not None:
        (root / TRAINING).write_text(json.dumps(extra, indent=1) + "\n")
        files.append(root / TRAINING)
    return sum(f.stat().st_size for f in files)


@dataclass
class LearnedPredicates:
    """A loaded checkpoint folder: :meth:`model` gives one predicate's classifier."""

    root: Path
    metadata: dict
    models: dict[str, PredicateModel] = field(default_factory=dict)

    @classmethod
    def load(cls, root: str | Path) -> "LearnedPredicates":
        root = Path(root)
        path = root / METADATA
        meta = read_manifest(path, "no learned predicates here (train some with: tamp train-predicates DOMAIN_DIR)",
                             "learned-predicates manifest")  # fmt: skip
        if meta.get("format") != FORMAT:
            raise TampError(f"{path}: format {meta.get('format')}, this version reads {FORMAT}")
        mismatch = layout_mismatch(meta.get("layout"))
        if mismatch:
            raise TampError(f"{path}: {mismatch}; retrain (tamp train-predicates)")
        models = {name: _load_one(root, name, entry, meta) for name, entry in meta.get("predicates", {}).items()}
        return cls(root, meta, models)

    def model(self, name: str, arity: int | None = None) -> PredicateModel:
        if name not in self.models:
            raise TampError(f"{self.root / METADATA}: no learned classifier for predicate {name} "
                            f"(trained: {', '.join(sorted(self.models)) or 'none'})")  # fmt: skip
        model = self.models[name]
        if arity is not None and model.arity != arity:
            raise TampError(f"{self.root / METADATA}: predicate {name} was trained with {model.arity} "
                            f"argument{'s' * (model.arity != 1)}, the domain's takes {arity}")  # fmt: skip
        return model


def _load_one(root: Path, name: str, entry: dict, meta: dict) -> PredicateModel:
    file = root / entry["checkpoint"]
    data = load_checkpoint(file, "predicate", name, METADATA)
    mismatch = layout_mismatch(data.get("layout"))
    if mismatch:
        raise TampError(f"{file}: {mismatch}; retrain (tamp train-predicates)")
    net = PointNet(CHANNELS, tuple(meta.get("widths", WIDTHS)), int(meta.get("head", HEAD)))
    try:
        net.load_state_dict(data["state"])
    except (RuntimeError, KeyError) as err:
        first = str(err).strip().splitlines()
        reason = first[-1] if first else err
        raise TampError(f"{file}: weights do not fit predicate {name}'s network ({reason})") from None
    net.eval()
    return PredicateModel(name, int(data.get("arity", entry.get("arity", 0))), net)
