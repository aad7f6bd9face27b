"""The symbolic initial state of a geometric problem, computed from its scene.

Every predicate the domain uses (in a skill's precondition or effect, or in the goal) is
decided by its registered classifier (see :mod:`predicates`) on every type-correct tuple
of objects that have bodies in the scene. Tuples that repeat an object are skipped: a
spatial relation of a body with itself (``(on a a)``) is meaningless. Declared predicates
that nothing uses cannot influence a plan and are left out.
"""

from __future__ import annotations

import inspect
import itertools
from dataclasses import dataclass, field

from tamp.geometry.classifiers import PREDICATES, Classifier
from tamp.errors import SourcePos, TampError
from tamp.geometry.scene import Scene
from tamp.model import Atom, Predicate, Problem
from tamp.model.formulas import subformulas


def instantiate_scene(problem: Problem, seed: int | None = None) -> Scene:
    """Sample ``problem.scene`` into ``problem.initial_scene`` and return it.

    When the problem has no written initial state (no ``:init`` section, and no atoms set
    in Python), ``problem.init`` becomes :func:`initial_atoms` of the sampled scene; a
    written ``:init`` is kept (:func:`check_init_matches_scene` compares the two).
    """
    if problem.scene is None:
        raise TampError(f"problem {problem.name} has no scene", problem.positions.get("define"))
    scene = problem.scene.sample(seed)
    problem.initial_scene = scene
    if "init" not in problem.positions and not problem.init:
        try:
            problem.init = initial_atoms(problem, scene)
        except TampError as err:
            raise err.with_source(problem.file, problem.source) if problem.source else err
    return scene


def used_predicates(problem: Problem) -> set[str]:
    """Names of the predicates in the domain's skills and the problem's goal."""
    roots = [problem.goal]
    for skill in problem.domain.skills.values():
        roots.extend((skill.precondition, skill.effect))
    return {node.predicate for root in roots for node in subformulas(root) if isinstance(node, Atom)}


def _scene_pos(problem: Problem) -> SourcePos | None:
    return problem.positions.get("scene") or problem.positions.get("scene-file")


def _classifier(problem: Problem, pred: Predicate) -> Classifier:
    """The registered classifier of ``pred``, checked to accept its arguments."""
    if pred.name not in PREDICATES:
        raise TampError(
            f"predicate {pred.name} has no geometric classifier, so the initial state cannot be computed "
            f"from the scene; write an (:init ...) section, or register one with "
            f"@register_predicate({pred.name!r}) (tamp.geometry.classifiers) in a file named by TAMP_PLUGINS",
            _scene_pos(problem),
        )
    classifier = PREDICATES.get(pred.name)
    try:
        inspect.signature(classifier).bind(None, *(p.name for p in pred.parameters))
    except TypeError:
        raise TampError(
            f"the classifier registered for {pred.name} does not take the predicate's "
            f"{pred.arity} argument{'s' * (pred.arity != 1)} (after the scene)",
            _scene_pos(problem),
        ) from None
    except ValueError:  # no signature (a builtin): trust it
        pass
    return classifier


def _tuples(problem: Problem, scene: Scene, pred: Predicate) -> list[tuple[str, ...]]:
    """Type-correct argument tuples of objects with bodies, without repeated objects."""
    candidates = [[o for o in problem.objects_of_type(p.type) if o in scene.bodies] for p in pred.parameters]
    return [args for args in itertools.product(*candidates) if len(set(args)) == len(args)]


def initial_atoms(problem: Problem, scene: Scene) -> list[Atom]:
    """The atoms true in ``scene``, by predicate (domain order) and argument tuple.

    A used predicate without a classifier is an error at the problem's scene section.
    """
    used = used_predicates(problem)
    return _evaluate(problem, scene, [p for p in problem.domain.predicates.values() if p.name in used])


def _evaluate(problem: Problem, scene: Scene, preds: list[Predicate]) -> list[Atom]:
    atoms: list[Atom] = []
    for pred in preds:
        classifier = _classifier(problem, pred)
        atoms.extend(Atom(pred.name, args) for args in _tuples(problem, scene, pred) if classifier(scene, *args))
    return atoms


@dataclass
class InitMismatch:
    """Where a written ``:init`` and the scene disagree (over classifiable atoms only)."""

    missing: list[Atom] = field(default_factory=list)  # true in the scene, absent from :init
    extra: list[Atom] = field(default_factory=list)  # in :init, false in the scene

    def __bool__(self) -> bool:
        return bool(self.missing or self.extra)

    def describe(self) -> str:
        lines = [f"{atom}: true in the scene, not in :init" for atom in self.missing]
        lines += [f"{atom}: in :init, false in the scene" for atom in self.extra]
        return "\n".join(lines)


def check_init_matches_scene(problem: Problem, scene: Scene) -> InitMismatch:
    """Compare ``problem.init`` with the atoms the scene implies.

    Only atoms the scene can decide take part: predicates with a classifier, arguments
    that all have bodies and are pairwise distinct.
    """
    used = used_predicates(problem)
    preds = [p for p in problem.domain.predicates.values() if p.name in used and p.name in PREDICATES]
    decidable = {p.name for p in preds}
    computed = _evaluate(problem, scene, preds)
    written = [
        a
        for a in problem.init
        if a.predicate in decidable and all(x in scene.bodies for x in a.args) and len(set(a.args)) == len(a.args)
    ]
    computed_set, written_set = set(computed), set(written)
    return InitMismatch(
        missing=[a for a in computed if a not in written_set],
        extra=[a for a in written if a not in computed_set],
    )

