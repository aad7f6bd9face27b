"""The learned feasibility model: one small MLP per skill, p(check succeeds | scene, skill, args, params).

Saved as a folder (default ``DOMAIN_DIR/feasibility/``)::

    feasibility.json   metadata and metrics: domain, feature names per skill, normalisation,
                       training set-up, held-out accuracy and ROC AUC per skill
    <skill>.pt         the MLP's state_dict (torch.save)

``FeasibilityModel.load(dir).predict(scene, skill, args, params=None)`` is a probability;
without ``params`` it is the maximum over a few parameters drawn from the skill's sampler
(the affordance of the skill, whatever grasp or placement is chosen).
"""

from __future__ import annotations

import json
import zlib
from dataclasses import dataclass, field
from pathlib import Path
from types import SimpleNamespace
from typing import Any, Callable

import numpy as np
import torch
from torch import nn

from tamp.errors import TampError
from tamp.manifests import load_checkpoint, read_manifest
from tamp.learned.feasibility.features import featurize

METADATA = "feasibility.json"
FORMAT = 1


def mlp(inputs: int, hidden: int = 64) -> nn.Module:
    return nn.Sequential(nn.Linear(inputs, hidden), nn.ReLU(), nn.Linear(hidden, hidden), nn.ReLU(), nn.Linear(hidden, 1))


@dataclass
class SkillModel:
    """One skill's network with its input normalisation."""

    net: nn.Module
    mean: np.ndarray
    std: np.ndarray
    features: list[str]
    hidden: int = 64
    constant: float | None = None  # trained on one class only: this probability, whatever the input

    def probabilities(self, x: np.ndarray) -> np.ndarray:
        if self.constant is not None:
            return np.full(len(x), self.constant, dtype=np.float64)
        z = (np.asarray(x, dtype=np.float32) - self.mean) / self.std
        with torch.no_grad():
            logits = self.net(torch.from_numpy(z.astype(np.float32))).squeeze(-1)
        return torch.sigmoid(logits).double().numpy()


@dataclass
class FeasibilityModel:
    skills: dict[str, SkillModel] = field(default_factory=dict)
    metadata: dict[str, Any] = field(default_factory=dict)
    param_samples: int = 8
    seed: int = 0

    # ------------------------------------------------------------------ prediction
    def predict(self, scene, skill: str, args, params: dict[str, Any] | None = None) -> float:
        """p(the geometric check of ``(skill args...)`` succeeds in ``scene``), in [0, 1]."""
        if skill not in self.skills:
            raise TampError(f"no feasibility model for skill {skill} (trained: {', '.join(sorted(self.skills))})")
        model = self.skills[skill]
        args = tuple(args)
        if params is not None:
            return float(model.probabilities(featurize(scene, skill, args, params)[None])[0])
        candidates = self.sample_params(scene, skill, args)
        if not candidates:
            return 0.0  # the sampler finds no parameters at all: the skill cannot run here
        x = np.stack([featurize(scene, skill, args, p) for p in candidates])
        return float(model.probabilities(x).max())

    def sample_params(self, scene, skill: str, args: tuple[str, ...]) -> list[dict[str, Any]]:
        """A few parameter samples from the skill's own sampler (seeded, no robot model needed)."""
        from tamp.verify.skills import SKILLS
        from tamp.verify.context import VerifyOptions

        if skill not in SKILLS:
            return [{}]
        ctx = SimpleNamespace(
            rng=np.random.default_rng([self.seed, zlib.crc32(repr((skill, args)).encode())]),
            options=VerifyOptions(samples_per_step=self.param_samples),
        )
        try:
            return list(SKILLS.get(skill)().sample(ctx, scene, args))[: self.param_samples]
        except (KeyError, AttributeError):  # an argument without a body, or a sampler needing more of ctx
            return []

    # ------------------------------------------------------------------ persistence
    def save(self, directory: str | Path) -> Path:
        out = Path(directory)
        out.mkdir(parents=True, exist_ok=True)
        meta = dict(self.metadata)
        meta["format"] = FORMAT
        meta["skills"] = {
            name: {
                **meta.get("skills", {}).get(name, {}),
                "checkpoint": f"{name}.pt",
                "features": m.features,
                "mean": m.mean.tolist(),
                "std": m.std.tolist(),
                "hidden": m.hidden,
                "constant": m.constant,
            }
            for name, m in self.skills.items()
        }
        for name, m in self.skills.items():
            torch.save(m.net.state_dict(), out / f"{name}.pt")
        (out / METADATA).write_text(json.dumps(meta, indent=2) + "\n")
        self.metadata = meta
        return out

    @classmethod
    def load(cls, directory: str | Path) -> "FeasibilityModel":
        root = Path(directory)
        meta = read_manifest(root / METADATA, "no such file (train one with: tamp train-feasibility DOMAIN_DIR)",
                             "feasibility model manifest")  # fmt: skip
        listed = meta.get("skills")
        if not isinstance(listed, dict) or not listed:
            raise TampError(f"{root / METADATA}: lists no skills (a 'skills' object, skill name -> entry)")
        skills = {}
        for name, entry in listed.items():
            try:
                file = root / entry["checkpoint"]
                net = mlp(len(entry["features"]), entry.get("hidden", 64))
                mean, std = (np.asarray(entry[k], dtype=np.float32) for k in ("mean", "std"))
            except (KeyError, TypeError) as err:
                raise TampError(f"{root / METADATA}: skill {name!r} has no valid {err} entry") from None
            try:
                net.load_state_dict(load_checkpoint(file))
            except RuntimeError as err:  # the weights' shapes are not the network the manifest describes
                first = str(err).strip().splitlines()[-1].strip()
                raise TampError(f"{file}: does not match skill {name!r} in {METADATA} ({first})") from None
            net.eval()
            skills[name] = SkillModel(net, mean, std, list(entry["features"]), entry.get("hidden", 64),
                                      entry.get("constant"))  # fmt: skip
        return cls(skills, meta, seed=int(meta.get("seed", 0)))


def affordance(model: FeasibilityModel | str | Path, default: float = 1.0) -> Callable[..., float]:
    """``(scene, skill, args) -> p(feasible)`` for planners (SayCan's p(c|s,l), Text2Motion's Q).

    The callable also accepts ``(problem, scene, step)``, the ``affordance=`` hook of the
    planners in :mod:`tamp.llm.planners` (``tamp.plan(problem, "saycan", affordance=fn)``).

    ``model`` is a :class:`FeasibilityModel` or the folder it was saved in. Skills the model
    was not trained on score ``default`` (no evidence against them).
    """
    if not isinstance(model, FeasibilityModel):
        model = FeasibilityModel.load(model)

    def score(*call) -> float:
        if len(call) == 3 and hasattr(call[2], "skill"):  # (problem, scene, step): the LLM planners' hook
            _, scene, step = call
            skill, args = step.skill, step.args
        else:
            scene, skill, args = call
        if skill not in model.skills:
            return default
        return model.predict(scene, skill, tuple(args))

    score.model = model  # type: ignore[attr-defined]
    return score
