"""Observe()'s ``predicates="learned"``: the learned classifiers on the rendered point cloud.

Registered with :data:`tamp.execute.observe.PERCEPTIONS` under ``"learned"`` (imported on
first use). Given the physics world and the geometric reading of it, the scene as
simulated (:meth:`~tamp.execute.physics.PhysicsWorld.observe`, with the fingers' values)
is rendered by the three cameras (:class:`tamp.learned.predicates.clouds.Renderer`, the renderer
the training data was made with) and every ground atom of the learned predicates the
problem uses is decided by its network. The state returned is the geometric one with the
learned predicates' atoms replaced by the learned answers (the other predicates, such as
``handempty`` or ``clear``, stay geometric); the disagreements are (atom, geometric,
learned) for every atom the two decide differently.

The checkpoint is ``DOMAIN_DIR/learned/predicates`` beside the problem's domain file,
unless :func:`use_checkpoint` names another; loaded checkpoints and renderers are cached.
"""

from __future__ import annotations

from pathlib import Path
from typing import TYPE_CHECKING

import numpy as np

from tamp.errors import TampError
from tamp.execute.observe import PERCEPTIONS, State
from tamp.learned.predicates.cli import checkpoint_dir
from tamp.learned.predicates.clouds import HAND, Renderer
from tamp.learned.predicates.data import ground, learned_predicates
from tamp.learned.predicates.model import LearnedPredicates, instance

if TYPE_CHECKING:
    from tamp.execute.physics import PhysicsWorld
    from tamp.geometry.scene import Scene
    from tamp.model import Problem

Disagreement = tuple[tuple[str, ...], bool, bool]  # (atom, geometric, learned)
SAMPLE_SEED = 0  # the point sampling of every observation (so one scene always reads the same)

_checkpoints: dict[Path, LearnedPredicates] = {}
_override: dict[str, Path] = {}
_renderers: dict[tuple, Renderer] = {}


def use_checkpoint(domain: str, root: str | Path | None) -> None:
    """Observe problems of ``domain`` (its name) with the checkpoint in ``root`` (None: the default)."""
    if root is None:
        _override.pop(domain, None)
    else:
        _override[domain] = Path(root)


def checkpoint_for(problem: "Problem") -> Path:
    if problem.domain.name in _override:
        return _override[problem.domain.name]
    if not problem.domain.file:
        raise TampError(f"domain {problem.domain.name} has no file, so no learned predicates beside it; "
                        "name a checkpoint with tamp.learned.predicates.perceive.use_checkpoint")  # fmt: skip
    return checkpoint_dir(Path(problem.domain.file).parent)


def load_checkpoint(root: Path) -> LearnedPredicates:
    key = root.resolve()
    if key not in _checkpoints:
        _checkpoints[key] = LearnedPredicates.load(root)
    return _checkpoints[key]


def _renderer(scene: "Scene") -> Renderer:
    key = tuple((name, body.shape, body.movable, body.color) for name, body in scene.bodies.items())
    if key not in _renderers:
        while len(_renderers) >= 2:
            _renderers.pop(next(iter(_renderers))).close()
        _renderers[key] = Renderer(scene)
    return _renderers[key]


def learned_state(problem: "Problem", scene: "Scene", fingers, geometric: State, learned: LearnedPredicates,
                  labels: "Scene | None" = None) -> tuple[State, list[Disagreement]]:  # fmt: skip
    """The state with the learned predicates' atoms decided on ``scene`` rendered, and the disagreements
    with ``geometric``. ``labels``: the scene whose objects are grounded (default ``scene``)."""
    rng = np.random.default_rng(SAMPLE_SEED)
    clouds = _renderer(scene).clouds(scene, fingers, rng)
    labels = labels if labels is not None else scene
    decided: dict[tuple[str, ...], bool] = {}
    for predicate in learned_predicates(problem):
        model = learned.model(predicate.name, predicate.arity)
        tuples = ground(problem, labels, predicate)
        if not tuples:
            continue
        batch = [instance(clouds, args, HAND, rng) for args in tuples]
        probs = model.probability(np.stack([b[0] for b in batch]), np.stack([b[1] for b in batch]))
        for args, prob in zip(tuples, probs):
            decided[(predicate.name, *args)] = bool(prob > 0.5)
    names = {atom[0] for atom in decided}
    state = frozenset({a for a in geometric if a[0] not in names} | {a for a, v in decided.items() if v})
    disagreements = [(atom, atom in geometric, value) for atom, value in sorted(decided.items())
                     if (atom in geometric) != value]  # fmt: skip
    return state, disagreements


@PERCEPTIONS.register("learned")
def perceive(problem: "Problem", world: "PhysicsWorld", scene: "Scene", geometric: State) -> tuple[State, list]:
    """Observe()'s learned reading of ``world`` (``scene``: the geometric reading it was classified on)."""
    learned = load_checkpoint(checkpoint_for(problem))
    fingers = world.fingers()
    return learned_state(problem, world.observe(), (fingers[0], fingers[-1]), geometric, learned, labels=scene)
