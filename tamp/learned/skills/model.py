"""Per-skill learned π and f_T: small MLPs on an object-centric observation, and their checkpoints.

Observation (:func:`features`, per control tick): the step's argument bodies in the tcp
frame (K x (position, quaternion), zero where the skill has fewer arguments), their mask
(K), the finger values (2), the arm joints q_t (7) and the last tick's joint change
q_t - q_{t-1} (7; zero on a skill's first tick): ``8 K + 16`` numbers. The policy predicts
the commanded next joint target as a change from q_t (normalised); the termination
classifier a logit that the skill has ended.

A checkpoint folder holds ``skills.json`` (skills, input sizes, normalisation statistics,
metrics, the command that regenerates it) and one ``<skill>.pt`` per skill (the two state
dicts with the skill's name and input size, loaded with ``weights_only=True``). Loading
checks the three agree and raises a :class:`~tamp.errors.TampError` naming the file and
the mismatch otherwise.
"""

from __future__ import annotations

import json
from dataclasses import dataclass
from pathlib import Path

import numpy as np
import torch

from tamp.errors import TampError
from tamp.manifests import load_checkpoint, read_manifest

METADATA = "skills.json"
FORMAT = 1
HIDDEN = 64
DOF = 7


def feature_size(k: int) -> int:
    """Observation length for ``k`` argument slots."""
    return 8 * k + 2 + 2 * DOF


def features(objects: np.ndarray, mask: np.ndarray, fingers: np.ndarray, q: np.ndarray,
             dq: np.ndarray) -> np.ndarray:  # fmt: skip
    """(T, 8K + 16) observations from per-tick arrays (as a demo episode stores them)."""
    objects = np.asarray(objects, dtype=np.float32)
    t = len(objects)
    parts = [objects.reshape(t, -1), np.asarray(mask, np.float32).reshape(t, -1),
             np.asarray(fingers, np.float32).reshape(t, 2), np.asarray(q, np.float32).reshape(t, DOF),
             np.asarray(dq, np.float32).reshape(t, DOF)]  # fmt: skip
    return np.concatenate(parts, axis=1)


def episode_features(episode: dict[str, np.ndarray]) -> np.ndarray:
    """:func:`features` of a recorded episode (dq restarts at each step)."""
    q = episode["q"]
    dq = np.zeros_like(q)
    if len(q) > 1:
        dq[1:] = q[1:] - q[:-1]
        dq[1:][episode["step"][1:] != episode["step"][:-1]] = 0.0
    return features(episode["objects"], episode["objects_mask"], episode["fingers"], q, dq)


def mlp(inputs: int, outputs: int, hidden: int = HIDDEN) -> torch.nn.Sequential:
    return torch.nn.Sequential(torch.nn.Linear(inputs, hidden), torch.nn.ReLU(), torch.nn.Linear(hidden, hidden),
                               torch.nn.ReLU(), torch.nn.Linear(hidden, outputs))  # fmt: skip


@dataclass
class Normaliser:
    """Per-feature affine normalisation, stored in the manifest as lists."""

    mean: np.ndarray
    std: np.ndarray

    @classmethod
    def fit(cls, x: np.ndarray, floor: float = 1e-6) -> "Normaliser":
        return cls(x.mean(axis=0).astype(np.float32), np.maximum(x.std(axis=0), floor).astype(np.float32))

    def to_dict(self) -> dict:
        return {"mean": self.mean.tolist(), "std": self.std.tolist()}

    @classmethod
    def from_dict(cls, data: dict) -> "Normaliser":
        return cls(np.asarray(data["mean"], np.float32), np.asarray(data["std"], np.float32))


@dataclass
class SkillModel:
    """One skill's π and f_T with their normalisation."""

    skill: str
    input_size: int
    policy: torch.nn.Module
    termination: torch.nn.Module
    x_norm: Normaliser  # observation
    y_norm: Normaliser  # target - q_t

    @classmethod
    def new(cls, skill: str, x: np.ndarray, dy: np.ndarray, hidden: int = HIDDEN) -> "SkillModel":
        return cls(skill, x.shape[1], mlp(x.shape[1], DOF, hidden), mlp(x.shape[1], 1, hidden),
                   Normaliser.fit(x), Normaliser.fit(dy))  # fmt: skip

    def _x(self, x) -> torch.Tensor:
        x = torch.as_tensor(np.asarray(x, dtype=np.float32))
        if x.shape[-1] != self.input_size:
            raise TampError(f"skill {self.skill}: observation of size {x.shape[-1]}, the model takes {self.input_size}")
        return (x - torch.as_tensor(self.x_norm.mean)) / torch.as_tensor(self.x_norm.std)

    def target(self, x, q) -> np.ndarray:
        """The next joint target(s) for observation(s) ``x`` at joints ``q``."""
        with torch.no_grad():
            dy = self.policy(self._x(x)).numpy() * self.y_norm.std + self.y_norm.mean
        return np.asarray(q, dtype=np.float32) + dy

    def ended(self, x) -> np.ndarray:
        """The probability that the skill has ended, per observation."""
        with torch.no_grad():
            return torch.sigmoid(self.termination(self._x(x))[..., 0]).numpy()


def save(root: str | Path, models: dict[str, SkillModel], extra: dict) -> int:
    """Write ``models`` to ``root``; the bytes written."""
    root = Path(root)
    root.mkdir(parents=True, exist_ok=True)
    entries = {}
    for name, m in models.items():
        file = f"{name}.pt"
        torch.save({"skill": name, "input_size": m.input_size, "policy": m.policy.state_dict(),
                    "termination": m.termination.state_dict()}, root / file)  # fmt: skip
        hidden = m.policy[0].out_features
        entries[name] = {"checkpoint": file, "input_size": m.input_size, "output_size": DOF, "hidden": hidden,
                         "x_norm": m.x_norm.to_dict(), "y_norm": m.y_norm.to_dict()}  # fmt: skip
    meta = {"format": FORMAT, "skills": entries, **extra}
    (root / METADATA).write_text(json.dumps(meta, indent=1))
    return sum((root / e["checkpoint"]).stat().st_size for e in entries.values()) + (root / METADATA).stat().st_size


@dataclass
class LearnedSkills:
    """A loaded checkpoint folder: :meth:`skill` gives one skill's model."""

    root: Path
    metadata: dict
    models: dict[str, SkillModel]

    @classmethod
    def load(cls, root: str | Path, input_size: int | None = None) -> "LearnedSkills":
        """Load every skill of ``root``; ``input_size`` (if given) must be what each model takes."""
        root = Path(root)
        path = root / METADATA
        meta = read_manifest(path, "no learned skills here (train some with: tamp train-skills DOMAIN_DIR)",
                             "learned-skills manifest")  # fmt: skip
        models = {}
        for name, entry in meta.get("skills", {}).items():
            models[name] = _load_one(root, name, entry, input_size)
        return cls(root, meta, models)

    @property
    def max_arguments(self) -> int:
        """The argument slots the models' observations hold (``tamp demos``' setting)."""
        return int(self.metadata.get("max_arguments", 2))

    def skill(self, name: str) -> SkillModel:
        if name not in self.models:
            raise TampError(f"{self.root / METADATA}: no learned model for skill {name} "
                            f"(trained: {', '.join(sorted(self.models)) or 'none'})")  # fmt: skip
        return self.models[name]


def _load_one(root: Path, name: str, entry: dict, input_size: int | None) -> SkillModel:
    file = root / entry["checkpoint"]
    if input_size is not None and entry["input_size"] != input_size:
        raise TampError(f"{file}: skill {name} takes observations of size {entry['input_size']}, "
                        f"expected {input_size}")  # fmt: skip
    data = load_checkpoint(file, "skill", name, METADATA)
    if data.get("input_size") != entry["input_size"]:
        raise TampError(f"{file}: input size {data.get('input_size')}, {METADATA} says {entry['input_size']}")
    hidden = int(entry.get("hidden", HIDDEN))
    model = SkillModel(name, entry["input_size"], mlp(entry["input_size"], DOF, hidden),
                       mlp(entry["input_size"], 1, hidden), Normaliser.from_dict(entry["x_norm"]),
                       Normaliser.from_dict(entry["y_norm"]))  # fmt: skip
    try:
        model.policy.load_state_dict(data["policy"])
        model.termination.load_state_dict(data["termination"])
    except (RuntimeError, KeyError) as err:
        first = str(err).strip().splitlines()
        raise TampError(f"{file}: weights do not fit skill {name}'s networks ({first[-1] if first else err})") from None
    model.policy.eval()
    model.termination.eval()
    return model
