"""Expert demonstrations: verified plans executed in PyBullet physics, recorded per control tick.

An episode loads one problem of a domain folder with a training seed (randomised poses),
plans it with ``bfs`` (geometric verification included), and executes the plan skill by
skill as Algorithm 1 does without faults: observe, verify the next skill's motion from the
observed scene (:class:`tamp.execute.motion.MotionPlanner`), run the default π
(:class:`~tamp.execute.policies.PlannedMotion`) with the default f_T. Nothing in
``tamp.execute`` is changed: a :class:`_Recorder` (a :class:`~tamp.execute.interfaces.Hooks`)
sees each commanded target (``arm_target``, called just before the tick's physics steps, so
the state read there is the tick's observation o_t) and a :class:`_LabelledTermination`
wraps f_T to see each tick's end (a segment ends when it answers anything but RUNNING).

One ``episode_NNNNN.npz`` per episode (arrays: :data:`ARRAYS`) and ``manifest.json``
(rewritten after every episode, so ``--resume`` picks up where a run stopped).
Seeds 0-9 are the benchmarks' and are refused.
"""

from __future__ import annotations

import fnmatch
import sys
import time
from dataclasses import dataclass, field
from pathlib import Path
from typing import TYPE_CHECKING

import numpy as np

from tamp.errors import TampError
from tamp.manifests import git_commit, read_manifest, write_json
from tamp.execute.interfaces import Hooks, Termination, TerminationCondition, Tick
from tamp.geometry.transforms import Pose

if TYPE_CHECKING:
    from tamp.execute.physics import PhysicsWorld
    from tamp.plan import Step

MANIFEST = "manifest.json"
FORMAT = 1
MIN_SEED = 10  # seeds 0-9 are the benchmarks'
PHASES = ("transit", "transfer", "approach", "retreat", "pull", "push", "grasp", "release", "other")
POINTS_PER_OBJECT = 512
CAMERA = {"target": (0.45, 0.0, 0.05), "distance": 1.1, "yaw": 90.0, "pitch": -50.0, "width": 160, "height": 120,
          "fov": 60.0}  # fmt: skip  # in front of the table, looking down at it over the robot's reach
PLAN_TIME_LIMIT = 60.0  # wall s per episode's planner call
MOTION_TIME_LIMIT = 30.0  # wall s per skill's motion verification

#: name -> (shape, meaning); T ticks, K = the domain's most skill parameters, S skills run.
ARRAYS: dict[str, tuple[str, str]] = {
    "time": ("(T,)", "simulated s at the start of the tick"),
    "q": ("(T, 7)", "arm joint values (rad) at the start of the tick: the observation's joints"),
    "fingers": ("(T, 2)", "finger joint values (m each) at the start of the tick"),
    "target": ("(T, 7)", "the arm joint target commanded for the tick: the expert's action q_{t+1}"),
    "q_next": ("(T, 7)", "arm joint values at the end of the tick"),
    "tcp": ("(T, 7)", "tcp pose in the world at the start of the tick: position (m), quaternion xyzw"),
    "objects": ("(T, K, 7)", "the step's argument bodies in the tcp frame: position, quaternion xyzw (0: none)"),
    "objects_mask": ("(T, K)", "1 where objects[:, k] is a body (the k-th argument of the step)"),
    "skill": ("(T,)", "index of the tick's skill in the manifest's skills"),
    "step": ("(T,)", "index of the tick's step in the plan"),
    "segment": ("(T,)", "index of the plan segment of the step being followed (grasp/release: the next one)"),
    "phase": ("(T,)", "index of the segment kind in the manifest's phases (grasp, release: the finger phases)"),
    "segment_end": ("(T,)", "1 on the tick where f_T ended a segment or finger phase"),
    "skill_end": ("(T,)", "1 on the last tick of a skill: the termination label"),
    "step_skill": ("(S,)", "skill index of each step run"),
    "step_args": ("(S, K)", "the step's arguments (strings, '' padded)"),
    "step_ok": ("(S,)", "1 where the skill's run ended in success"),
    "success": ("()", "1 when the goal held in the simulated scene at the end"),
    "pc_points": ("(S, 2, K, P, 3)", "--point-clouds: world points of each argument body at the skill's start "
                                     "and end (depth camera, segmentation mask), sampled to P"),  # fmt: skip
    "pc_valid": ("(S, 2, K)", "--point-clouds: 1 where the body was seen (else pc_points is 0)"),
}


@dataclass
class EpisodeResult:
    """One recorded episode, as the manifest lists it."""

    index: int
    seed: int
    problem: str
    file: str
    success: bool
    plan: list[str] = field(default_factory=list)
    ticks: int = 0
    skills: int = 0
    reason: str = ""
    seconds: float = 0.0

    def to_dict(self) -> dict:
        return dict(self.__dict__)


class _Recorder(Hooks):
    """Per-tick observations (at ``arm_target``: before the tick's physics steps) and labels."""

    def __init__(self, world: "PhysicsWorld", k: int) -> None:
        self.world, self.k = world, k
        self.rows: dict[str, list] = {n: [] for n in ("time", "q", "fingers", "target", "q_next", "tcp", "objects",
                                                      "objects_mask", "skill", "step", "segment", "phase",
                                                      "segment_end", "skill_end")}  # fmt: skip
        self.args: list[str] = []
        self.skill = self.step = 0
        self._pending = False

    def begin(self, skill: int, step: int, args: list[str]) -> None:
        self.skill, self.step = skill, step
        self.args = [a for a in args if a in self.world.bodies][: self.k]

    def arm_target(self, q: list[float]) -> list[float]:
        world, rows = self.world, self.rows
        if self._pending:  # a target without a tick after it (never, with PlannedMotion): drop it
            for name in ("time", "q", "fingers", "target", "tcp", "objects", "objects_mask"):
                rows[name].pop()
        tcp = Pose.from_matrix(world.tcp())
        objects = np.zeros((self.k, 7))
        mask = np.zeros(self.k, dtype=np.uint8)
        for i, name in enumerate(self.args):
            local = world.hand_to_object(name)
            objects[i] = (*local.position, *local.quat)
            mask[i] = 1
        rows["time"].append(world.time)
        rows["q"].append(world.q())
        rows["fingers"].append(world.fingers())
        rows["target"].append(list(q))
        rows["tcp"].append((*tcp.position, *tcp.quat))
        rows["objects"].append(objects)
        rows["objects_mask"].append(mask)
        self._pending = True
        return q

    def labelled(self, tick: Tick, result: Termination) -> None:
        """The tick's f_T answer: closes the row opened by ``arm_target``."""
        if not self._pending:
            return
        rows = self.rows
        kind = tick.segment["kind"]
        rows["q_next"].append(self.world.q())
        rows["skill"].append(self.skill)
        rows["step"].append(self.step)
        rows["segment"].append(tick.segment_index)
        rows["phase"].append(PHASES.index(kind) if kind in PHASES else len(PHASES) - 1)
        rows["segment_end"].append(int(result != Termination.RUNNING))
        rows["skill_end"].append(0)
        self._pending = False

    def end_skill(self) -> None:
        if self.rows["skill_end"]:
            self.rows["skill_end"][-1] = 1

    def arrays(self) -> dict[str, np.ndarray]:
        dtypes = {"skill": np.int16, "step": np.int16, "segment": np.int16, "phase": np.int8,
                  "segment_end": np.uint8, "skill_end": np.uint8, "objects_mask": np.uint8,
                  "time": np.float64}  # fmt: skip
        shapes = {"q": (0, 7), "fingers": (0, 2), "target": (0, 7), "q_next": (0, 7), "tcp": (0, 7),
                  "objects": (0, self.k, 7), "objects_mask": (0, self.k)}  # fmt: skip
        out = {}
        for name, values in self.rows.items():
            dtype = dtypes.get(name, np.float32)
            out[name] = np.asarray(values, dtype=dtype) if values else np.zeros(shapes.get(name, (0,)), dtype=dtype)
        return out


class _LabelledTermination(TerminationCondition):
    """f_T as given, with each answer passed to the recorder."""

    def __init__(self, inner: TerminationCondition, recorder: _Recorder) -> None:
        self.inner, self.recorder = inner, recorder

    @property
    def reason(self) -> str:
        return getattr(self.inner, "reason", "")

    def begin(self, step, motion: dict) -> None:
        self.inner.begin(step, motion)

    def check(self, world: "PhysicsWorld", tick: Tick) -> Termination:
        result = self.inner.check(world, tick)
        self.recorder.labelled(tick, result)
        return result


# ---------------------------------------------------------------------- point clouds


def point_clouds(world: "PhysicsWorld", names: list[str], k: int, points: int,
                 rng: np.random.Generator) -> tuple[np.ndarray, np.ndarray]:  # fmt: skip
    """(k, points, 3) world points of each named body seen by the depth camera (segmentation
    mask), sampled with replacement to ``points``, and (k,) whether each was seen."""
    from tamp.sim.bullet import pybullet as p

    c = CAMERA
    w, h = c["width"], c["height"]
    view = p.computeViewMatrixFromYawPitchRoll(c["target"], c["distance"], c["yaw"], c["pitch"], 0, 2)
    proj = p.computeProjectionMatrixFOV(c["fov"], w / h, 0.05, 5.0)
    _, _, _, depth, seg = p.getCameraImage(w, h, view, proj, renderer=p.ER_TINY_RENDERER,
                                           physicsClientId=world.client)  # fmt: skip
    depth = np.asarray(depth, dtype=np.float64).reshape(h, w)
    seg = np.asarray(seg, dtype=np.int64).reshape(h, w)
    # Unproject: PyBullet's matrices are column-major (OpenGL); depth is the window z in [0, 1].
    inverse = np.linalg.inv(np.asarray(proj).reshape(4, 4).T @ np.asarray(view).reshape(4, 4).T)
    u, v = np.meshgrid(np.arange(w), np.arange(h))
    ndc = np.stack([(2 * u + 1) / w - 1, 1 - (2 * v + 1) / h, 2 * depth - 1, np.ones_like(depth)], axis=-1)
    world_points = ndc.reshape(-1, 4) @ inverse.T
    world_points = world_points[:, :3] / world_points[:, 3:]
    out = np.zeros((k, points, 3), dtype=np.float32)
    seen = np.zeros(k, dtype=np.uint8)
    flat = seg.reshape(-1)
    for i, name in enumerate(names[:k]):
        hits = np.flatnonzero(flat == world.bodies[name])
        if len(hits):
            out[i] = world_points[rng.choice(hits, points, replace=len(hits) < points)]
            seen[i] = 1
    return out, seen


# ---------------------------------------------------------------------- episodes


def _max_parameters(domain) -> int:
    return max((len(s.parameters) for s in domain.skills.values()), default=1) or 1


def record_episode(problem, seed: int, skills: list[str], k: int, point_cloud: bool = False,
                   points: int = POINTS_PER_OBJECT) -> tuple[dict[str, np.ndarray], EpisodeResult]:  # fmt: skip
    """Plan ``problem`` (loaded with ``seed``) with bfs and execute it in physics, recording every tick."""
    import tamp
    from tamp.deadline import Deadline
    from tamp.execute.algorithm import Logic
    from tamp.execute.motion import MotionPlanner
    from tamp.execute.observe import observe
    from tamp.execute.physics import PhysicsWorld
    from tamp.execute.policies import policy_for, termination_for

    start = time.perf_counter()
    result = EpisodeResult(0, seed, problem.name, "", False)
    plan = tamp.plan(problem, planner="bfs", seed=seed, time_limit=PLAN_TIME_LIMIT)
    steps: list["Step"] = list(plan.steps) if plan.solved else []
    result.plan = [str(s) for s in steps]
    extra: dict[str, list] = {"step_skill": [], "step_args": [], "step_ok": [], "pc_points": [], "pc_valid": []}
    if not plan.solved:
        result.reason = f"no plan: {plan.reason}"
    rng = np.random.default_rng(seed)
    logic = Logic(problem)
    with PhysicsWorld(problem.initial_scene, seed=seed) as world:
        recorder = _Recorder(world, k)
        motions = MotionPlanner(problem.initial_scene, seed)
        for i, step in enumerate(steps):
            scene, _ = observe(problem, world)
            motion = motions.next_motion(scene, steps[i:], Deadline.after(MOTION_TIME_LIMIT))
            if not motion.ok:
                result.reason = f"step {i} {step}: {motion.reason}"
                break
            if step.skill not in skills:
                skills.append(step.skill)
            recorder.begin(skills.index(step.skill), i, list(step.args))
            clouds = [point_clouds(world, recorder.args, k, points, rng)] if point_cloud else []
            run = policy_for(step.skill).execute(world, step, motion.record,
                                                 _LabelledTermination(termination_for(step.skill), recorder),
                                                 recorder)  # fmt: skip
            recorder.end_skill()
            if point_cloud:
                clouds.append(point_clouds(world, recorder.args, k, points, rng))
                extra["pc_points"].append(np.stack([c[0] for c in clouds]))
                extra["pc_valid"].append(np.stack([c[1] for c in clouds]))
            extra["step_skill"].append(skills.index(step.skill))
            extra["step_args"].append((list(step.args) + [""] * k)[:k])
            extra["step_ok"].append(int(run.ok))
            result.skills += 1
            if not run.ok:
                result.reason = f"step {i} {step}: {run.reason}"
                break
        else:
            if steps:
                _, state = observe(problem, world)
                result.success = logic.goal_holds(state)
                if not result.success:
                    result.reason = "the plan ran to its end and the goal does not hold in the simulated scene"
    arrays = recorder.arrays()
    s = len(extra["step_skill"])
    arrays["step_skill"] = np.asarray(extra["step_skill"], dtype=np.int16).reshape(s)
    arrays["step_args"] = np.asarray(extra["step_args"], dtype=str).reshape(s, k)
    arrays["step_ok"] = np.asarray(extra["step_ok"], dtype=np.uint8).reshape(s)
    arrays["success"] = np.asarray(int(result.success), dtype=np.uint8)
    if point_cloud:
        arrays["pc_points"] = np.asarray(extra["pc_points"], dtype=np.float32).reshape(s, 2, k, points, 3)
        arrays["pc_valid"] = np.asarray(extra["pc_valid"], dtype=np.uint8).reshape(s, 2, k)
    result.ticks = len(arrays["q"])
    result.seconds = round(time.perf_counter() - start, 3)
    return arrays, result


def load_manifest(out: str | Path) -> dict:
    return read_manifest(Path(out) / MANIFEST, "no demonstrations manifest (record some with: tamp demos DOMAIN_DIR)",
                         "demonstrations manifest")  # fmt: skip


def record(domain_dir: str | Path, episodes: int, out: str | Path | None = None, seed: int = 1000,
           resume: bool = False, point_cloud: bool = False, problems: str = "*", command: str = "",
           log=sys.stderr) -> dict:  # fmt: skip
    """Record ``episodes`` episodes of ``domain_dir`` into ``out`` (default ``DOMAIN_DIR/demos``);
    episode ``i`` is problem ``i mod n`` (of the problem files matching ``problems``) with seed
    ``seed + i``. ``resume`` keeps the episodes already written. The manifest."""
    from tamp.learned.domain_folder import domain_problems

    if episodes < 1:
        raise TampError("--episodes must be positive")
    if seed < MIN_SEED:
        raise TampError(f"--seed {seed}: seeds 0-{MIN_SEED - 1} are the benchmarks'; use training seeds (e.g. 1000)")
    domain, paths = domain_problems(domain_dir)
    paths = [p for p in paths if fnmatch.fnmatch(p.stem, problems)]
    if not paths:
        raise TampError(f"{domain_dir}: no problem with a scene matches {problems!r}")
    target = Path(out) if out is not None else Path(domain_dir) / "demos"
    target.mkdir(parents=True, exist_ok=True)
    k = _max_parameters(domain)
    manifest = {"format": FORMAT, "domain": str(Path(domain_dir) / "domain.pddl"), "skills": [],
                "phases": list(PHASES), "max_arguments": k, "point_clouds": point_cloud,
                "points_per_object": POINTS_PER_OBJECT if point_cloud else 0, "camera": CAMERA,
                "arrays": {n: {"shape": s, "meaning": m} for n, (s, m) in ARRAYS.items()},
                "command": command, "git_commit": git_commit(), "episodes": []}  # fmt: skip
    done: dict[int, dict] = {}
    if resume and (target / MANIFEST).is_file():
        old = load_manifest(target)
        if old.get("max_arguments") != k or bool(old.get("point_clouds")) != point_cloud:
            raise TampError(f"{target / MANIFEST}: recorded with other settings (max_arguments, point_clouds); "
                            "record into another --out")  # fmt: skip
        manifest["skills"] = list(old.get("skills", []))
        done = {e["index"]: e for e in old.get("episodes", []) if (target / e["file"]).is_file()}
    skills: list[str] = manifest["skills"]
    import tamp

    for i in range(episodes):
        if i in done:
            manifest["episodes"].append(done[i])
            print(f"demos: episode {i + 1}/{episodes} seed {done[i]['seed']}: already recorded", file=log)
            continue
        path = paths[i % len(paths)]
        problem = tamp.load_problem(str(path), domain, seed=seed + i)
        arrays, result = record_episode(problem, seed + i, skills, k, point_cloud)
        result.index, result.file = i, f"episode_{i:05d}.npz"
        np.savez_compressed(target / result.file, **arrays)
        manifest["episodes"].append(result.to_dict())
        manifest["episodes"].sort(key=lambda e: e["index"])
        write_json(target / MANIFEST, manifest)
        status = "ok" if result.success else f"failed ({result.reason})"
        print(f"demos: episode {i + 1}/{episodes} seed {seed + i} {path.stem}: {status}, {result.skills} skills, "
              f"{result.ticks} ticks, {result.seconds:.1f} s", file=log)  # fmt: skip
    manifest["episodes"].sort(key=lambda e: e["index"])
    write_json(target / MANIFEST, manifest)
    return manifest


def load_episode(out: str | Path, entry: dict) -> dict[str, np.ndarray]:
    """One episode's arrays (``entry``: its manifest record)."""
    path = Path(out) / entry["file"]
    try:
        with np.load(path) as data:
            return {name: data[name] for name in data.files}
    except (OSError, ValueError) as err:
        raise TampError(f"{path}: cannot read this episode ({err})") from None
