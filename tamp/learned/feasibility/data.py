"""Labelled feasibility data from the geometric checks of random symbolically-applicable skills.

For each geometric problem of a domain (a problem file with a scene), scenes are sampled
with many seeds; from each, a walk applies skills that are applicable in the symbolic state
(grounded from the scene's classified initial state). Each step samples the skill's
continuous parameters with its own sampler and runs its ``check`` (IK, collisions, motion
plans): one labelled example ``(scene, skill, args, params) -> check.ok`` per call. A
successful check advances the walk to the resulting scene (and the symbolic successor); a
failed one tries another parameter sample, then another skill.

A fraction ``guided`` of the walks follow one of the problem's shortest symbolic plans
(one of the first few, chosen at random) instead of random skills, trying one random
alternative skill per step as well: random walks rarely reach the states where skills late
in a task run (pull or push with the hook in hand, placing on the rack), so without them
those skills see few feasible examples.
"""

from __future__ import annotations

import sys
import time
import zlib
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, Callable

import numpy as np

from tamp.learned.domain_folder import domain_problems
from tamp.learned.feasibility.features import featurize


@dataclass
class Example:
    skill: str
    args: tuple[str, ...]
    features: np.ndarray
    label: int
    problem: str
    seed: int
    reason: str = ""


@dataclass
class Dataset:
    examples: list[Example] = field(default_factory=list)
    params: dict[str, dict[str, Any]] = field(default_factory=dict)  # a parameter sample per skill (feature layout)
    arity: dict[str, int] = field(default_factory=dict)
    seconds: float = 0.0

    def skills(self) -> list[str]:
        return sorted({e.skill for e in self.examples})

    def arrays(self, skill: str) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """Features, labels and scene seeds of one skill's examples."""
        rows = [e for e in self.examples if e.skill == skill]
        x = np.stack([e.features for e in rows]).astype(np.float32)
        y = np.asarray([e.label for e in rows], dtype=np.float32)
        groups = np.asarray([zlib.crc32(f"{e.problem}/{e.seed}".encode()) for e in rows])
        return x, y, groups

    def counts(self) -> dict[str, tuple[int, int]]:
        """(feasible, infeasible) examples per skill."""
        out: dict[str, tuple[int, int]] = {}
        for e in self.examples:
            pos, neg = out.get(e.skill, (0, 0))
            out[e.skill] = (pos + e.label, neg + 1 - e.label)
        return out


def _key(op) -> tuple[str, tuple[str, ...]]:
    return op.name, op.args


class _Stopped(Exception):
    pass


def generate(
    domain_dir: str | Path,
    samples: int = 300,
    seed: int = 0,
    max_walk: int = 6,
    params_per_step: int = 2,
    motion_time_limit: float = 0.3,
    progress: Callable[[int, int], None] | None = None,
    guided: float = 0.5,
    skeletons: int = 8,
) -> Dataset:
    """``samples`` labelled checks, spread round-robin over the domain's geometric problems.

    ``guided``: the fraction of walks that follow one of the first ``skeletons`` symbolic
    plans of the problem (see the module doc)."""
    import tamp
    from tamp.verify.skills import SKILLS
    from tamp.grounding import ground
    from tamp.search.enumerate import enumerate_plans
    from tamp.verify.context import GeometryContext, VerifyOptions

    start = time.perf_counter()
    domain, paths = domain_problems(domain_dir)
    rng = np.random.default_rng(seed)
    data = Dataset()
    contexts: dict[Path, GeometryContext] = {}
    plans: dict[Path, list[list[tuple]]] = {}  # the first symbolic plans of each problem, as op keys
    impls = {name: SKILLS.get(name)() for name in domain.skills if name in SKILLS}
    options = VerifyOptions(samples_per_step=max(params_per_step, 2), motion_time_limit=motion_time_limit,
                            motion_check_limit=None, time_limit=1e9)  # the committed checkpoints' data: time-limited queries

    def record(problem_name, scene_seed, scene, skill, args, params, ok, reason):
        data.examples.append(Example(skill, args, featurize(scene, skill, args, params), int(ok), problem_name, scene_seed, reason))
        data.params.setdefault(skill, params)
        data.arity.setdefault(skill, len(args))
        if progress:
            progress(len(data.examples), samples)
        if len(data.examples) >= samples:
            raise _Stopped

    scene_seed = 0
    stalled = 0
    try:
        while len(data.examples) < samples:
            before = len(data.examples)
            for path in paths:
                scene_seed += 1
                problem = tamp.load_problem(str(path), domain, seed=int(seed * 100003 + scene_seed))
                scene = problem.initial_scene
                if path not in contexts:
                    contexts[path] = GeometryContext(scene, options, seed)
                ctx = contexts[path]
                ctx.rng = np.random.default_rng([seed, scene_seed])
                task = ground(problem)
                if path not in plans:
                    plans[path] = [[_key(task.ops[i]) for i in plan] for plan, _ in
                                   zip(enumerate_plans(task, max_length=max_walk, time_limit=5.0), range(skeletons))]  # fmt: skip
                skeleton = None
                if plans[path] and rng.random() < guided:
                    skeleton = plans[path][int(rng.integers(len(plans[path])))]
                _walk(task, impls, ctx, scene, skeleton, rng, max_walk, params_per_step,
                      lambda *a: record(problem.name, scene_seed, *a))  # fmt: skip
            stalled = stalled + 1 if len(data.examples) == before else 0
            if stalled >= 3:
                break
    except _Stopped:
        pass
    data.seconds = time.perf_counter() - start
    return data


def _walk(task, impls: dict, ctx, scene, skeleton: list | None, rng: np.random.Generator, max_walk: int,
          params_per_step: int, record: Callable) -> None:  # fmt: skip
    """One labelled walk from the task's initial state: at each depth up to 3 random
    applicable skills (or, following ``skeleton``, one alternative and then the planned
    step) have up to ``params_per_step`` samples checked and recorded (``record(scene,
    skill, args, params, ok, reason)``); the walk goes on from a feasible one."""
    state = task.init
    for depth in range(max_walk):
        ops = [i for i, _ in task.successors(state) if task.ops[i].name in impls]
        rng.shuffle(ops)
        if skeleton is not None:
            if depth >= len(skeleton):
                break
            planned = [i for i in ops if _key(task.ops[i]) == skeleton[depth]]
            # the alternative is labelled first, so the walk still follows the plan
            ops = [i for i in ops if i not in planned][:1] + planned
        advanced = False
        for i in ops[:3] if skeleton is None else ops:
            op = task.ops[i]
            impl = impls[op.name]
            on_plan = skeleton is not None and _key(op) == skeleton[depth]
            feasible = []
            for params in list(impl.sample(ctx, scene, op.args))[:params_per_step]:
                outcome = impl.check(ctx, scene, op.args, params)
                record(scene, op.name, op.args, params, outcome.ok, outcome.reason)
                if outcome.ok:
                    feasible.append(outcome)
                    if not on_plan:  # a planned step labels all samples and goes on with a random feasible one
                        break
            if feasible and (skeleton is None or on_plan):
                outcome = feasible[int(rng.integers(len(feasible)))]
                scene, state, advanced = outcome.scene, op.apply(state), True
                break
        if not advanced:
            break


def stderr_progress(label: str = "data") -> Callable[[int, int], None]:
    """A progress printer: a line on stderr every 10% of the total."""
    state = {"last": -1, "start": time.perf_counter()}

    def show(done: int, total: int) -> None:
        step = max(total // 10, 1)
        if done // step != state["last"] or done == total:
            state["last"] = done // step
            print(f"{label}: {done}/{total} checks ({time.perf_counter() - state['start']:.1f} s)", file=sys.stderr, flush=True)

    return show
