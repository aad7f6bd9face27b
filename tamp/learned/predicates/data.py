"""Labelled point clouds of ground atoms: the training and held-out data of the learned predicates.

For every problem file with a scene in each domain folder and every seed (a training range
and a disjoint held-out range), a *scene set*: the problem loaded with that seed (its
randomised scene), planned with ``bfs`` (geometric verification included) and the plan
replayed kinematically (:func:`tamp.sim.replay.replay`) to collect states along it:

* ``initial``: the sampled scene;
* ``plan``: per step its first waypoint and the last waypoint of each motion segment (a
  box lifted in the hand, held over its place, the gripper open around it before the
  grasp, a box just pushed under the rack), plus :data:`RANDOM_WAYPOINTS` random ones.
  The replay data keeps the fingers open throughout; where an object is held they are set
  to the values with which the physics holds it (:func:`holding_fingers`), as Observe sees;
* ``rearranged``: :data:`REARRANGED` copies of the scene with the boxes put at random on the
  table (near and under fixed bodies such as the rack, too), on fixed bodies' tops and on
  each other (towers), so that ``under`` and stacked ``on`` are not rare.

Each state is rendered (:class:`tamp.learned.predicates.clouds.Renderer`, three cameras) and every
type-correct ground atom of the learned predicates the domain uses (``on(a, b)`` for every
ordered pair, ``inhand(a)``, ``under(a, rack)``) becomes one instance
(:func:`tamp.learned.predicates.model.instance`) labelled by the geometric classifier
(:mod:`predicates`) on that state's scene. Balance: every positive is kept, and every
negative with the hand by the object (the gripper open around a box before the grasp, just
let go of it, holding another beside it: the hard ones); another negative is kept while a
split's other negatives of that predicate number under :data:`NEGATIVE_RATIO` times its
positives plus :data:`NEGATIVE_SLACK` (counts carried across scene sets in the manifest;
the hard negatives do not count, else they would crowd out the rest: an ``under``
classifier trained so calls boxes on the rack's top or beside it under).

One ``part_NNNNN.npz`` per scene set (arrays: :data:`ARRAYS`) and ``manifest.json``,
rewritten after every scene set, so ``--resume`` picks up where a run stopped.
"""

from __future__ import annotations

import fnmatch
import itertools
import json
import sys
import time
import zlib
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from tamp.errors import TampError
from tamp.manifests import git_commit, read_manifest, write_json
from tamp.geometry.robot import FINGER_OPENING
from tamp.geometry.scene import Box, Grasp, Scene
from tamp.geometry.transforms import Pose
from tamp.learned.predicates.clouds import HAND, Renderer, cameras
from tamp.learned.predicates.model import LEARNED, POINTS, instance, layout, layout_mismatch
from tamp.learned.skills.demos import MIN_SEED

MANIFEST = "manifest.json"
FORMAT = 1
KINDS = ("initial", "plan", "rearranged")
RANDOM_WAYPOINTS = 1  # per plan step, besides its first waypoint and each segment's last
REARRANGED = 16  # per scene set
NEGATIVE_RATIO = 1.5
NEGATIVE_SLACK = 50
PLAN_TIME_LIMIT = 30.0  # wall s per scene set's planner call

#: name -> (shape, meaning); M instances in the part.
ARRAYS: dict[str, tuple[str, str]] = {
    "points": ("(M, P, 3)", "float16: points relative to the first argument's centroid, in model.SCALE units"),
    "segments": ("(M, P)", "int8: the segment of each point (0 first argument, 1 second, 2 hand; -1 none)"),
    "label": ("(M,)", "uint8: the geometric classifier's answer on the state's scene"),
    "predicate": ("(M,)", "int8: index of the predicate in the manifest's predicates"),
    "frame": ("(M,)", "int16: index of the state in the scene set"),
    "kind": ("(M,)", "int8: index of the state's kind in the manifest's kinds"),
    "args": ("(M, 2)", "str: the atom's arguments ('' padded)"),
}


@dataclass
class State:
    """One state to render and label: the scene, the finger values, where it comes from."""

    scene: Scene
    fingers: tuple[float, float]
    kind: str


def learned_predicates(problem) -> list:
    """The domain's predicates with a learned classifier (:data:`LEARNED`) that the problem uses."""
    from tamp.geometry.initial_state import used_predicates

    used = used_predicates(problem)
    return [p for p in problem.domain.predicates.values() if p.name in LEARNED and p.name in used]


def ground(problem, scene: Scene, predicate) -> list[tuple[str, ...]]:
    """Type-correct argument tuples of objects with bodies, without repeated objects (as the initial state's)."""
    candidates = [[o for o in problem.objects_of_type(p.type) if o in scene.bodies] for p in predicate.parameters]
    return [args for args in itertools.product(*candidates) if len(set(args)) == len(args)]


def label(scene: Scene, predicate: str, args: tuple[str, ...]) -> bool:
    """The geometric classifier's answer."""
    from tamp.geometry.classifiers import classify

    return classify(scene, predicate, args)


# ---------------------------------------------------------------------- states


def plan_states(problem, geometry: dict, rng: np.random.Generator) -> list[State]:
    """States along a verified plan (its replay data): see the module docstring."""
    from tamp.sim.bullet import pybullet as p
    from tamp.sim.replay import replay
    from tamp.sim.world import PyBulletWorld
    from tamp.verify.replay import pose_from_list

    wanted: set[tuple[int, int, int]] = set()
    for s, step in enumerate(geometry["steps"]):
        segments = step["segments"]
        if not segments:
            continue
        wanted.add((s, 0, 0))
        for j, segment in enumerate(segments):
            wanted.add((s, j, len(segment["waypoints"]) - 1))
        sizes = [len(seg["waypoints"]) for seg in segments]
        for _ in range(RANDOM_WAYPOINTS):
            j = int(rng.choice(len(sizes), p=np.asarray(sizes) / sum(sizes)))
            wanted.add((s, j, int(rng.integers(sizes[j]))))
    base = problem.initial_scene
    states = []
    closed: dict[tuple, tuple[float, float]] = {}  # (held body, grasp) -> the finger values holding it
    with PyBulletWorld(base) as world:
        kw = {"physicsClientId": world.client}
        for frame in replay(world, geometry):
            if (frame.step, frame.segment, frame.index) not in wanted:
                continue
            segment = geometry["steps"][frame.step]["segments"][frame.segment]
            bodies = {}
            for name, body in base.bodies.items():
                position, quat = p.getBasePositionAndOrientation(world.bodies[name], **kw)
                bodies[name] = body.moved(Pose(tuple(position), tuple(quat))) if body.movable else body
            q = tuple(s[0] for s in p.getJointStates(world.robot, world.joints, **kw))
            held = None if segment["grasp"] is None else Grasp(segment["held"], pose_from_list(segment["grasp"]))
            fingers = tuple(float(v) for v in segment["fingers"])
            robot = base.with_q(tuple(float(v) for v in q)).robot
            scene = Scene(robot, bodies, held)
            if held is not None:  # the replay data keeps the fingers open; physics closes them on the object
                key = (held.body, tuple(np.round(segment["grasp"], 5)))
                if key not in closed:
                    closed[key] = holding_fingers(scene)
                fingers = closed[key]
            states.append(State(scene, (fingers[0], fingers[-1]), "plan"))
    return states


def holding_fingers(scene: Scene) -> tuple[float, float]:
    """The finger values with which the physics holds ``scene``'s held object (the fingers closed on it)."""
    from tamp.execute.physics import PhysicsWorld

    with PhysicsWorld(scene) as world:
        left, right = world.fingers()[0], world.fingers()[-1]
    return float(left), float(right)


def _support_height(item, xy: np.ndarray) -> float | None:
    """The highest upward face of ``item`` over ``xy`` (None: none)."""
    from tamp.geometry.surfaces import horizontal_faces, over

    heights, triangles = horizontal_faces(item, up=True)
    mask = over(triangles, xy)
    return float(heights[mask].max()) if np.any(mask) else None


def rearranged(scene: Scene, rng: np.random.Generator) -> Scene:
    """``scene`` with its box-shaped movable bodies placed at random: on the table (anywhere in
    the boxes' region, or near and under another fixed body), on a fixed body's top, or on
    another box. Boxes do not overlap; a box that finds no free place keeps its pose."""
    from tamp.geometry.surfaces import bounds

    boxes = [n for n in scene.movable() if isinstance(scene.body(n).shape, Box)]
    fixed = scene.fixed()
    if not boxes or not fixed:
        return scene

    def area(name: str) -> float:
        lo, hi = bounds(scene.body(name))
        return float(np.prod(hi[:2] - lo[:2]))

    fixed = sorted(fixed, key=area, reverse=True)
    table, others = fixed[0], fixed[1:]
    xy0 = np.array([scene.body(n).pose.position[:2] for n in scene.movable()])
    lo, hi = xy0.min(axis=0) - 0.12, xy0.max(axis=0) + 0.12
    placed: list[tuple[np.ndarray, float, float]] = []  # xy, bottom z, top z
    for name in rng.permutation(boxes):
        size = np.asarray(scene.body(name).shape.size)
        for _ in range(12):
            weights = {"table": 0.25, "near": 0.4 * bool(others), "top": 0.15 * bool(others),
                       "stack": 0.2 * bool(placed)}  # fmt: skip
            w = np.asarray(list(weights.values()))
            mode = list(weights)[int(rng.choice(len(w), p=w / w.sum()))]
            if mode == "table":
                xy = rng.uniform(lo, hi)
                bottom = _support_height(scene.body(table), xy)
            elif mode == "near":  # on the table around (and under) another fixed body
                blo, bhi = bounds(scene.body(others[int(rng.integers(len(others)))]))
                xy = rng.uniform(blo[:2] - 0.06, bhi[:2] + 0.06)
                bottom = _support_height(scene.body(table), xy)
            elif mode == "top":
                other = scene.body(others[int(rng.integers(len(others)))])
                blo, bhi = bounds(other)
                xy = rng.uniform(blo[:2] + 0.03, bhi[:2] - 0.03)
                bottom = _support_height(other, xy)
            else:
                uxy, _, top = placed[int(rng.integers(len(placed)))]
                xy, bottom = uxy + rng.uniform(-0.015, 0.015, 2), top
            if bottom is None:
                continue
            top = bottom + float(size[2])
            if any(np.linalg.norm(xy - pxy) < 0.065 and min(top, pt) - max(bottom, pb) > 1e-3
                   for pxy, pb, pt in placed):  # fmt: skip
                continue
            yaw = float(rng.uniform(-np.pi / 4, np.pi / 4))
            position = (float(xy[0]), float(xy[1]), bottom + float(size[2]) / 2 + 5e-4)
            quat = (0.0, 0.0, float(np.sin(yaw / 2)), float(np.cos(yaw / 2)))
            scene = scene.with_pose(str(name), Pose(position, quat))
            placed.append((xy, bottom, top))
            break
    return scene


# ---------------------------------------------------------------------- instances


def state_instances(problem, renderer: Renderer, state: State, rng: np.random.Generator) -> list[tuple]:
    """(predicate, args, label, points, segments) of every ground atom of the learned predicates in ``state``."""
    clouds = renderer.clouds(state.scene, state.fingers, rng)
    out = []
    for predicate in learned_predicates(problem):
        for args in ground(problem, state.scene, predicate):
            points, segments = instance(clouds, args, HAND, rng)
            out.append((predicate.name, args, label(state.scene, predicate.name, args), points, segments))
    return out


def scene_set(problem, seed: int, rng: np.random.Generator, plan: bool = True) -> list[State]:
    """The states of one scene set: initial, along a bfs plan, rearranged."""
    import tamp

    scene = problem.initial_scene
    opening = (FINGER_OPENING, FINGER_OPENING)
    states = [State(scene, opening, "initial")]
    if plan:
        result = tamp.plan(problem, "bfs", seed=seed, time_limit=PLAN_TIME_LIMIT)
        if result.solved and result.geometry is not None:
            states += plan_states(problem, result.geometry, rng)
    states += [State(rearranged(scene, rng), opening, "rearranged") for _ in range(REARRANGED)]
    return states


def _seed_of(seed: int, domain: str, problem: str) -> int:
    return zlib.crc32(f"{domain}/{problem}/{seed}".encode())


def load_manifest(out: str | Path) -> dict:
    return read_manifest(Path(out) / MANIFEST,
                         "no predicate data here (make some with: tamp train-predicates DOMAIN_DIR --data DIR)",
                         "predicate-data manifest")  # fmt: skip


def _jobs(domain_dirs: list, problems: str, train_seeds: list[int], held_out_seeds: list[int]) -> list[tuple]:
    """(domain dir, domain, problem path, split, seed) per set to make; bad seeds raise."""
    from tamp.learned.domain_folder import domain_problems

    if not train_seeds and not held_out_seeds:
        raise TampError("predicate data needs training or held-out seeds")
    if set(train_seeds) & set(held_out_seeds):
        raise TampError("the training and held-out seed ranges overlap")
    if min(list(train_seeds) + list(held_out_seeds)) < MIN_SEED:
        raise TampError(f"seeds 0-{MIN_SEED - 1} are the benchmarks'; use others (e.g. 1000)")
    jobs = []
    for domain_dir in domain_dirs:
        domain, paths = domain_problems(domain_dir)
        paths = [p for p in paths if fnmatch.fnmatch(p.stem, problems)]
        if not paths:
            raise TampError(f"{domain_dir}: no problem with a scene matches {problems!r}")
        for split, seeds in (("train", list(train_seeds)), ("held_out", list(held_out_seeds))):
            jobs += [(domain_dir, domain, path, split, seed) for seed in seeds for path in paths]
    return jobs


def _instances(problem, states, rng: np.random.Generator, kept: dict[str, list[int]],
               balance: bool) -> tuple[list[tuple], dict, dict]:  # fmt: skip
    """The rows of one scene set (each state's instances, in a random order, negatives kept
    up to the ratio unless hard), the kept (negatives, positives) per predicate and the
    hard negatives; ``kept`` (the split's running counts) is updated."""
    rows: list[tuple] = []
    counts = {p: [0, 0] for p in LEARNED}
    hard = {p: 0 for p in LEARNED}
    with Renderer(problem.initial_scene) as renderer:
        for f, state in enumerate(states):
            items = state_instances(problem, renderer, state, rng)
            for j in rng.permutation(len(items)):
                name, args, value, points, segments = items[j]
                neg, pos = kept[name]
                near_hand = bool(np.any(segments == 2))  # a hard negative: the hand is by the object
                if balance and not (value or near_hand) and neg >= NEGATIVE_RATIO * pos + NEGATIVE_SLACK:
                    continue
                if value or not near_hand or not balance:  # hard negatives do not use up the others' share
                    kept[name][int(value)] += 1
                    counts[name][int(value)] += 1
                else:
                    hard[name] += 1
                rows.append((name, args, value, points, segments, f, state.kind))
    return rows, counts, hard


def _save_rows(path: Path, rows: list[tuple]) -> None:
    m = len(rows)
    np.savez_compressed(
        path,
        points=np.asarray([r[3] for r in rows], np.float16).reshape(m, POINTS, 3),
        segments=np.asarray([r[4] for r in rows], np.int8).reshape(m, POINTS),
        label=np.asarray([r[2] for r in rows], np.uint8),
        predicate=np.asarray([LEARNED.index(r[0]) for r in rows], np.int8),
        frame=np.asarray([r[5] for r in rows], np.int16),
        kind=np.asarray([KINDS.index(r[6]) for r in rows], np.int8),
        args=np.asarray([(list(r[1]) + [""])[:2] for r in rows], dtype=str).reshape(m, 2),
    )  # fmt: skip


def build(domain_dirs: list[str | Path], out: str | Path, train_seeds: list[int], held_out_seeds: list[int],
          resume: bool = False, problems: str = "*", command: str = "", log=sys.stderr,
          balance: bool = True) -> dict:  # fmt: skip
    """Make (or, with ``resume``, complete) the data of ``domain_dirs`` in ``out``; the manifest.
    ``balance=False``: keep every negative (every ground atom of every state)."""
    import tamp

    jobs = _jobs(domain_dirs, problems, train_seeds, held_out_seeds)
    target = Path(out)
    target.mkdir(parents=True, exist_ok=True)
    settings = {"format": FORMAT, "predicates": list(LEARNED), "kinds": list(KINDS), "layout": layout(),
                "cameras": cameras(),
                "rearranged": REARRANGED, "random_waypoints": RANDOM_WAYPOINTS,
                "negative_ratio": NEGATIVE_RATIO if balance else None,
                "hard_negatives": "the hand by the object: all kept, outside the ratio",
                "negative_slack": NEGATIVE_SLACK if balance else None}  # fmt: skip
    settings = json.loads(json.dumps(settings))  # as the manifest holds them (tuples as lists)
    manifest = {**settings, "domains": [str(Path(d)) for d in domain_dirs], "train_seeds": list(train_seeds),
                "held_out_seeds": list(held_out_seeds), "problems": problems,
                "arrays": {n: {"shape": s, "meaning": m} for n, (s, m) in ARRAYS.items()},
                "command": command, "git_commit": git_commit(), "kept": {}, "sets": []}  # fmt: skip
    done: dict[str, dict] = {}
    if resume and (target / MANIFEST).is_file():
        old = load_manifest(target)
        if any(old.get(k) != v for k, v in settings.items()):
            raise TampError(f"{target / MANIFEST}: made with other settings (layout, cameras, balance); "
                            "make the data in another --data folder")  # fmt: skip
        done = {s["key"]: s for s in old.get("sets", []) if (target / s["file"]).is_file()}
    kept: dict[str, dict[str, list[int]]] = {s: {p: [0, 0] for p in LEARNED} for s in ("train", "held_out")}
    start_all = time.perf_counter()
    for i, (domain_dir, domain, path, split, seed) in enumerate(jobs):
        key = f"{domain.name}/{path.stem}/{seed}"
        prefix = f"predicate-data: [{i + 1}/{len(jobs)}] {key} ({split})"
        if key in done:
            entry = done[key]
            for name, (neg, pos) in entry["kept"].items():
                kept[split][name][0] += neg
                kept[split][name][1] += pos
            manifest["sets"].append(entry)
            print(f"{prefix}: already made", file=log)
            continue
        start = time.perf_counter()
        rng = np.random.default_rng(_seed_of(seed, domain.name, path.stem))
        problem = tamp.load_problem(str(path), domain, seed=seed)
        states = scene_set(problem, seed, rng)
        rows, counts, hard = _instances(problem, states, rng, kept[split], balance)
        file = f"part_{zlib.crc32(key.encode()):08x}.npz"
        m = len(rows)
        _save_rows(target / file, rows)
        seconds = time.perf_counter() - start
        plan_states_n = sum(s.kind == "plan" for s in states)
        entry = {"key": key, "domain": str(domain_dir), "problem": path.stem, "seed": seed, "split": split,
                 "file": file, "states": len(states), "plan_states": plan_states_n, "instances": m,
                 "kept": counts, "hard_negatives": hard, "seconds": round(seconds, 2)}  # fmt: skip
        manifest["sets"].append(entry)
        manifest["kept"] = kept
        write_json(target / MANIFEST, manifest)
        positives = ", ".join(f"{n} {c[1]}/{c[0] + c[1] + hard[n]}" for n, c in counts.items() if c[0] + c[1] + hard[n])
        print(f"{prefix}: {len(states)} states ({plan_states_n} along the plan), {m} instances "
              f"(positives {positives}), {seconds:.1f} s", file=log)  # fmt: skip
    manifest["kept"] = kept
    manifest["seconds"] = round(time.perf_counter() - start_all, 1)
    write_json(target / MANIFEST, manifest)
    return manifest


@dataclass
class Split:
    """One split's instances of one predicate."""

    points: np.ndarray  # (M, P, 3) float32
    segments: np.ndarray  # (M, P) int8
    label: np.ndarray  # (M,) float32
    seeds: list[int]
    kind: np.ndarray | None = None  # (M,) index into KINDS

    def __len__(self) -> int:
        return len(self.label)


def load(out: str | Path) -> tuple[dict, dict[str, dict[str, Split]]]:
    """(manifest, {split: {predicate: Split}}) of a data folder."""
    manifest = load_manifest(out)
    mismatch = layout_mismatch(manifest.get("layout"))
    if mismatch:
        raise TampError(f"{Path(out) / MANIFEST}: {mismatch}; make the data again")
    parts: dict[str, dict[str, list]] = {"train": {}, "held_out": {}}
    seeds: dict[str, set[int]] = {"train": set(), "held_out": set()}
    for entry in manifest["sets"]:
        path = Path(out) / entry["file"]
        try:
            with np.load(path) as data:
                arrays = {k: data[k] for k in ("points", "segments", "label", "predicate", "kind")}
        except (OSError, ValueError, KeyError) as err:
            raise TampError(f"{path}: cannot read this part ({err})") from None
        seeds[entry["split"]].add(int(entry["seed"]))
        for index, name in enumerate(manifest["predicates"]):
            mask = arrays["predicate"] == index
            if mask.any():
                parts[entry["split"]].setdefault(name, []).append({k: v[mask] for k, v in arrays.items()})
    out_splits: dict[str, dict[str, Split]] = {}
    for split, by_name in parts.items():
        out_splits[split] = {}
        for name, items in by_name.items():
            joined = {k: np.concatenate([x[k] for x in items]) for k in ("points", "segments", "label", "kind")}
            out_splits[split][name] = Split(joined["points"].astype(np.float32), joined["segments"],
                                            joined["label"].astype(np.float32), sorted(seeds[split]),
                                            joined["kind"])  # fmt: skip
    return manifest, out_splits
