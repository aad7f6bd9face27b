"""Imitation of the recorded expert: per-skill π (joint + operational-space loss) and f_T (BCE).

π: observation -> next joint target, as a normalised change from q_t. The loss is the
joint-space MSE (normalised units) plus ``lam`` times the operational-space MSE of the
tcp and two points 10 cm along its x and y axes (so orientation counts), each through the
torch FK (:mod:`tamp.learned.skills.fk`), in units of the data's per-tick tcp motion.

f_T: observation -> logit that the skill has ended. The recorded label is 1 on a skill's
last tick only; the arm is at rest over the few ticks before it, which no observation
tells apart, so the training label is 1 over the last :data:`TERMINAL_WINDOW` ticks (a
stop that early is within the reached tolerance). The positive class is weighted by the
class ratio.

Held out: the episodes of the last seeds (:data:`HELD_OUT` of them, at least one), so the
metrics are on scenes the networks have not seen. Reported per skill: joint RMSE (rad)
and tcp error (mm) of the predicted targets against the expert's, with the same for
"hold q_t" as a baseline; termination accuracy per tick, the false-early-termination rate
(ticks before the window the classifier calls ended, over all such ticks) and, per skill
run, how many it would end early and how many it ends within the window (detected).
"""

from __future__ import annotations

import time
from dataclasses import asdict, dataclass
from pathlib import Path

import numpy as np
import torch

from tamp.errors import TampError
from tamp.learned.skills.demos import load_episode, load_manifest
from tamp.learned.skills.fk import panda_fk
from tamp.learned.skills.model import LearnedSkills, SkillModel, episode_features, save

TERMINAL_WINDOW = 4  # ticks (33 ms at 120 Hz control)
HELD_OUT = 0.25  # fraction of episodes (by seed, the last ones) held out
LAMBDA = 1.0  # weight of the operational-space loss
BATCH = 256
LR = 2e-3


@dataclass
class SkillData:
    """One skill's ticks: observations, joints, expert targets, labels, and the run each tick belongs to."""

    x: np.ndarray
    q: np.ndarray
    target: np.ndarray
    label: np.ndarray  # 1 over the last TERMINAL_WINDOW ticks of each run
    end: np.ndarray  # the recorded label: 1 on the last tick
    run: np.ndarray  # (episode, step) id per tick

    @staticmethod
    def concat(parts: list["SkillData"]) -> "SkillData":
        return SkillData(*(np.concatenate([getattr(p, f) for p in parts]) for f in SkillData.__dataclass_fields__))


@dataclass
class SkillMetrics:
    skill: str
    train_ticks: int
    held_out_ticks: int
    policy_loss: float  # final training loss (joint + lam * operational, normalised units)
    joint_rmse: float  # rad, held out
    hold_joint_rmse: float  # rad, held out: the "target = q_t" baseline
    tcp_error_mm: float  # held out, mean
    hold_tcp_error_mm: float
    termination_accuracy: float  # per tick, held out, against the windowed label
    false_early_rate: float  # ticks before the window called ended / ticks before the window
    runs: int  # held-out skill runs
    runs_ended_early: int  # runs in which the classifier fires before the window
    runs_detected: int  # runs in which it fires within the window

    def to_dict(self) -> dict:
        return asdict(self)


@dataclass
class TrainReport:
    out: Path
    metrics: dict[str, SkillMetrics]  # skills with held-out runs
    bytes: int
    seconds: float
    skills: list[str]  # every skill trained


def skill_data(episodes: list[tuple[int, dict]], skills: list[str]) -> dict[str, SkillData]:
    """Per skill name, the ticks of ``episodes`` ((id, arrays) pairs)."""
    parts: dict[str, list[SkillData]] = {}
    for eid, e in episodes:
        if len(e["q"]) == 0:
            continue
        x = episode_features(e)
        steps = e["step"].astype(np.int64)
        label = np.zeros(len(steps), dtype=np.float32)
        for s in np.unique(steps):
            idx = np.flatnonzero(steps == s)
            if e["skill_end"][idx].any():  # a run that ended (always, for recorded skills)
                label[idx[-TERMINAL_WINDOW:]] = 1.0
        for k in np.unique(e["skill"]):
            m = e["skill"] == k
            run = eid * 1000 + steps[m]
            parts.setdefault(skills[int(k)], []).append(
                SkillData(x[m], e["q"][m], e["target"][m], label[m], e["skill_end"][m].astype(np.float32), run))
    return {name: SkillData.concat(p) for name, p in parts.items()}


def load_demos(demos: str | Path) -> tuple[dict, list[tuple[int, dict]], list[tuple[int, dict]]]:
    """(manifest, training episodes, held-out episodes) of the successful episodes of ``demos``."""
    manifest = load_manifest(demos)
    entries = sorted((e for e in manifest["episodes"] if e["success"]), key=lambda e: e["seed"])
    if len(entries) < 2:
        raise TampError(f"{Path(demos)}: {len(entries)} successful episodes; training holds some out, it needs >= 2")
    n_out = max(1, int(round(HELD_OUT * len(entries))))
    loaded = [(e["index"], load_episode(demos, e)) for e in entries]
    return manifest, loaded[:-n_out], loaded[-n_out:]


def _points(fk, q: torch.Tensor) -> torch.Tensor:
    """(N, 3, 3): the tcp and points 10 cm along its x and y axes."""
    t = fk(q)
    origin = t[:, :3, 3]
    return torch.stack([origin, origin + 0.1 * t[:, :3, 0], origin + 0.1 * t[:, :3, 1]], dim=1)


def fit(model: SkillModel, data: SkillData, epochs: int, seed: int, lam: float = LAMBDA) -> float:
    """Train ``model``'s π and f_T on ``data``; the last epoch's mean policy loss."""
    fk = panda_fk()
    gen = torch.Generator().manual_seed(seed)
    x = (torch.as_tensor(data.x) - torch.as_tensor(model.x_norm.mean)) / torch.as_tensor(model.x_norm.std)
    q = torch.as_tensor(data.q, dtype=torch.float32)
    target = torch.as_tensor(data.target, dtype=torch.float32)
    ymean, ystd = torch.as_tensor(model.y_norm.mean), torch.as_tensor(model.y_norm.std)
    with torch.no_grad():
        goal_points = _points(fk, target)
        # The tcp's motion per tick sets the operational loss's unit (as y_norm does the joints').
        scale = torch.clamp((goal_points - _points(fk, q)).norm(dim=-1).mean(), min=1e-5)
    label = torch.as_tensor(data.label)
    positives = float(label.sum())
    pos_weight = torch.tensor((len(label) - positives) / max(positives, 1.0))
    bce = torch.nn.BCEWithLogitsLoss(pos_weight=pos_weight)
    opt_p = torch.optim.Adam(model.policy.parameters(), lr=LR)
    opt_t = torch.optim.Adam(model.termination.parameters(), lr=LR)
    model.policy.train()
    model.termination.train()
    last = float("nan")
    for _ in range(epochs):
        order = torch.randperm(len(x), generator=gen)
        total, batches = 0.0, 0
        for start in range(0, len(x), BATCH):
            b = order[start:start + BATCH]
            pred = model.policy(x[b])
            joint = ((pred - (target[b] - q[b] - ymean) / ystd) ** 2).mean()
            predicted = q[b] + pred * ystd + ymean
            operational = (((_points(fk, predicted) - goal_points[b]) / scale) ** 2).sum(-1).mean()
            loss = joint + lam * operational
            opt_p.zero_grad()
            loss.backward()
            opt_p.step()
            term = bce(model.termination(x[b])[:, 0], label[b])
            opt_t.zero_grad()
            term.backward()
            opt_t.step()
            total, batches = total + loss.item(), batches + 1
        last = total / max(batches, 1)
    model.policy.eval()
    model.termination.eval()
    return last


def evaluate(model: SkillModel, data: SkillData, train_ticks: int = 0, loss: float = float("nan")) -> SkillMetrics:
    """Held-out metrics of ``model`` on ``data``."""
    fk = panda_fk()
    pred = model.target(data.x, data.q)
    with torch.no_grad():
        tcp = lambda a: fk.position(torch.as_tensor(a, dtype=torch.float64)).numpy()  # noqa: E731
        goal = tcp(data.target)
        tcp_error = np.linalg.norm(tcp(pred) - goal, axis=1).mean() * 1000
        hold_error = np.linalg.norm(tcp(data.q) - goal, axis=1).mean() * 1000
    ended = model.ended(data.x) > 0.5
    label = data.label > 0.5
    before = ~label
    early_runs = detected = 0
    runs = np.unique(data.run)
    for r in runs:
        m = data.run == r
        early_runs += int(np.any(ended[m] & before[m]))
        detected += int(np.any(ended[m] & label[m]))
    return SkillMetrics(
        skill=model.skill,
        train_ticks=train_ticks,
        held_out_ticks=len(data.x),
        policy_loss=round(loss, 5),
        joint_rmse=float(np.sqrt(((pred - data.target) ** 2).mean())),
        hold_joint_rmse=float(np.sqrt(((data.q - data.target) ** 2).mean())),
        tcp_error_mm=float(tcp_error),
        hold_tcp_error_mm=float(hold_error),
        termination_accuracy=float((ended == label).mean()),
        false_early_rate=float((ended & before).sum() / max(before.sum(), 1)),
        runs=len(runs),
        runs_ended_early=early_runs,
        runs_detected=detected,
    )


def train_skills(domain_dir: str | Path, demos: str | Path | None = None, epochs: int = 200,
                 out: str | Path | None = None, seed: int = 0, command: str = "") -> TrainReport:  # fmt: skip
    """Train one π and one f_T per skill on the demos of ``domain_dir`` (default ``DOMAIN_DIR/demos``);
    save them to ``out`` (default ``DOMAIN_DIR/skills``)."""
    torch.manual_seed(seed)
    start = time.perf_counter()
    demos = Path(demos) if demos is not None else Path(domain_dir) / "demos"
    manifest, train, held = load_demos(demos)
    skills = manifest["skills"]
    train_data, held_data = skill_data(train, skills), skill_data(held, skills)
    models: dict[str, SkillModel] = {}
    metrics: dict[str, SkillMetrics] = {}
    for i, name in enumerate(sorted(train_data)):
        data = train_data[name]
        model = SkillModel.new(name, data.x, data.target - data.q)
        loss = fit(model, data, epochs, seed + i)
        models[name] = model
        if name in held_data:
            metrics[name] = evaluate(model, held_data[name], len(data.x), loss)
    target = Path(out) if out is not None else Path(domain_dir) / "learned" / "skills"  # where compare reads them
    extra = {"demos": str(demos), "max_arguments": manifest["max_arguments"], "epochs": epochs, "seed": seed,
             "lambda": LAMBDA, "terminal_window": TERMINAL_WINDOW, "command": command,
             "train_seeds": _seeds(manifest, train),
             "held_out_seeds": _seeds(manifest, held), "metrics": {n: m.to_dict() for n, m in metrics.items()},
             "features": "objects in the tcp frame (K x 7), their mask (K), fingers (2), q (7), q - q_prev (7)",
             }  # fmt: skip
    size = save(target, models, extra)
    return TrainReport(target, metrics, size, time.perf_counter() - start, sorted(models))


def evaluate_checkpoint(checkpoint: str | Path, demos: str | Path) -> dict[str, SkillMetrics]:
    """Metrics of a saved checkpoint on the held-out episodes of ``demos`` (input sizes must agree)."""
    manifest, _, held = load_demos(demos)
    from tamp.learned.skills.model import feature_size

    learned = LearnedSkills.load(checkpoint, input_size=feature_size(manifest["max_arguments"]))
    data = skill_data(held, manifest["skills"])
    return {name: evaluate(learned.skill(name), d) for name, d in sorted(data.items())}


def _seeds(manifest: dict, episodes: list[tuple[int, dict]]) -> list[int]:
    by_index = {e["index"]: e["seed"] for e in manifest["episodes"]}
    return [int(by_index[i]) for i, _ in episodes]


def metrics_table(metrics: dict[str, SkillMetrics]) -> str:
    """A plain-text table of held-out metrics, one skill per row."""
    head = (f"{'skill':<10} {'ticks':>6} {'loss':>8} {'q rmse':>8} {'(hold)':>8} {'tcp mm':>7} {'(hold)':>7} "
            f"{'f_T acc':>7} {'early':>6} {'runs':>4} {'early':>5} {'found':>5}")  # fmt: skip
    rows = [head]
    for m in metrics.values():
        rows.append(f"{m.skill:<10} {m.train_ticks:>6} {m.policy_loss:>8.4f} {m.joint_rmse:>8.5f} "
                    f"{m.hold_joint_rmse:>8.5f} {m.tcp_error_mm:>7.3f} {m.hold_tcp_error_mm:>7.3f} "
                    f"{m.termination_accuracy:>7.4f} {m.false_early_rate:>6.4f} {m.runs:>4} "
                    f"{m.runs_ended_early:>5} {m.runs_detected:>5}")  # fmt: skip
    return "\n".join(rows)

