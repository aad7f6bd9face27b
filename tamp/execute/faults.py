"""Seeded fault injection: what goes wrong while skills execute, and the record of it.

A :class:`FaultSpec` is parsed from ``displace=0.3,drop=0.2,slip=0.1,intruder=0.1,noise=0.005``:
each rate is a probability per skill the fault can act on (``displace`` only before a
pick, ``drop`` and ``slip`` only while an object is carried, ``intruder`` only before a
place), ``noise`` the standard deviation (rad) of joint tracking noise on every commanded
target, ``limit`` the most faults a run gets. Kinds are looked up by name in
:data:`FAULT_KINDS`; :class:`Faults` is the :class:`~tamp.execute.interfaces.Hooks` object
the policies call, seeded by the run seed.
"""

from __future__ import annotations

import math
from dataclasses import asdict, dataclass, field
from typing import TYPE_CHECKING, Any

import numpy as np

from tamp.errors import TampError
from tamp.execute.interfaces import Hooks
from tamp.geometry.scene import Box, Scene
from tamp.geometry.transforms import Pose
from tamp.plan import Step
from tamp.registry import Registry

if TYPE_CHECKING:
    from tamp.execute.motion import SkillMotion
    from tamp.execute.physics import PhysicsWorld

DISPLACE_RANGE = (0.03, 0.06)  # m: "several centimetres", enough to miss a top-down grasp
SLIP_RANGE = (0.01, 0.03)  # m the held object slides in the fingers
HELD_DELAY = (0.05, 0.5)  # simulated s into a skill's transfer at which drop / slip act
TRANSFER = "transfer"  # the segment kind that carries the held object between supports
CLEARANCE = 0.065  # m between a displaced box's centre and any other body's (5 cm boxes must not overlap)


@dataclass
class FaultRecord:
    """One injected fault. ``recovered``: the run reached the goal after it (set at the end)."""

    kind: str
    step: int  # index of the executed skill (0-based, in the order skills ran)
    skill: str
    sim_time: float
    body: str | None = None
    detail: str = ""
    recovered: bool = False

    def to_dict(self) -> dict[str, Any]:
        return asdict(self)


@dataclass
class SkillContext:
    """What a fault kind sees of the skill about to run."""

    index: int
    step: Step
    motion: "SkillMotion"
    scene: Scene  # as observed before the skill

    def picked(self) -> str | None:
        """The body the skill grasps: held in one of its segments, not held before it."""
        if self.scene.held is not None:
            return None
        return next((s["held"] for s in self.motion.record["segments"] if s.get("held")), None)

    def placed(self) -> str | None:
        """The body the skill puts down: held before it, not after it."""
        after = self.motion.scene_after
        if self.scene.held is None or after is None or after.held is not None:
            return None
        return self.scene.held.body


class FaultKind:
    """One kind of fault; every method defaults to doing nothing."""

    name = ""
    # What the spec's number is: "rate", a probability per eligible skill; "std", the size of
    # a fault that acts for the whole run from the first skill (started once, then target()).
    value = "rate"
    seen = False  # a change at the skill's start the executor observes before acting (else it acts unaware)

    def eligible(self, skill: SkillContext) -> bool:
        """Whether this kind can act on ``skill`` at all (rates count only eligible skills)."""
        return False

    def start(self, fx: "Faults", world: "PhysicsWorld", skill: SkillContext) -> FaultRecord | None:
        """Act when the skill starts (after its motion was planned); the record, if it acted."""
        return None

    def tick(self, fx: "Faults", world: "PhysicsWorld", segment: dict, elapsed: float) -> FaultRecord | None:
        """Act during a control tick of an armed skill; the record, if it acted (once per skill)."""
        return None

    def target(self, fx: "Faults", q: np.ndarray, value: float) -> np.ndarray:
        """A whole-run fault's change to the commanded joint target ``q`` (while it moves)."""
        return q


FAULT_KINDS: Registry[FaultKind] = Registry("fault kind")


def register_fault(cls: type[FaultKind]) -> type[FaultKind]:
    FAULT_KINDS.register(cls.name)(cls())
    return cls


def _box_height(scene: Scene, name: str) -> float | None:
    shape = scene.body(name).shape
    return shape.size[2] if isinstance(shape, Box) else None


@register_fault
class Displace(FaultKind):
    """The box about to be picked is moved several cm on its support (after its grasp was planned)."""

    name = "displace"

    def eligible(self, skill: SkillContext) -> bool:
        picked = skill.picked()
        return picked is not None and _box_height(skill.scene, picked) is not None  # a box, not the hook

    def start(self, fx, world, skill):
        body = skill.picked()
        scene = skill.scene
        pose = scene.body(body).pose
        others = [np.asarray(b.pose.position[:2]) for n, b in scene.bodies.items() if n != body and b.movable]
        for _ in range(20):  # a direction that does not push the box into another one
            angle = fx.rng.uniform(-math.pi, math.pi)
            distance = fx.rng.uniform(*DISPLACE_RANGE)
            xy = np.asarray(pose.position[:2]) + distance * np.array([math.cos(angle), math.sin(angle)])
            if all(np.linalg.norm(xy - o) >= CLEARANCE for o in others):
                break
        else:
            return None
        world.set_body_pose(body, Pose((float(xy[0]), float(xy[1]), pose.position[2] + 0.002), pose.quat))
        return fx.record(self.name, body, f"moved {distance * 100:.1f} cm")


@register_fault
class Intruder(FaultKind):
    """Another box appears where the held object is about to be placed, before the robot acts:
    it observes the box there and must place elsewhere, back up or replan."""

    name = "intruder"
    seen = True

    def eligible(self, skill: SkillContext) -> bool:
        return skill.placed() is not None and bool(self._candidates(skill))

    @staticmethod
    def _candidates(skill: SkillContext) -> list[str]:
        """Boxes that are free to move: not held, nothing resting on them, not under the target."""
        scene, target = skill.scene, skill.motion.scene_after.body(skill.placed()).pose.position
        out = []
        for name, body in scene.bodies.items():
            if not body.movable or name == skill.placed() or _box_height(scene, name) is None:
                continue
            xy = np.asarray(body.pose.position[:2])
            if np.linalg.norm(xy - np.asarray(target[:2])) < CLEARANCE:
                continue  # the support of the placement (a tower's top block)
            covered = any(o != name and other.movable and other.pose.position[2] > body.pose.position[2] + 0.01
                          and np.linalg.norm(np.asarray(other.pose.position[:2]) - xy) < 0.04
                          for o, other in scene.bodies.items())  # fmt: skip
            if not covered:
                out.append(name)
        return out

    def start(self, fx, world, skill):
        placed = skill.placed()
        target = skill.motion.scene_after.body(placed).pose
        name = str(fx.rng.choice(self._candidates(skill)))
        lift = (_box_height(skill.scene, name) - (_box_height(skill.scene, placed) or 0.0)) / 2
        x, y, z = target.position
        world.set_body_pose(name, Pose((x, y, z + lift + 0.002), target.quat))
        return fx.record(self.name, name, f"put where {placed} is to be placed")


class _WhileHeld(FaultKind):
    """A fault that acts once, some simulated time into carrying the held object: a transfer
    segment, well above the table (right after a grasp, a slipped or dropped object would be
    teleported into the support it was lifted from)."""

    def eligible(self, skill: SkillContext) -> bool:
        return any(s["kind"] == TRANSFER and s.get("held") for s in skill.motion.record["segments"])

    def start(self, fx, world, skill):
        fx.delays[self.name] = fx.rng.uniform(*HELD_DELAY)
        return None

    def tick(self, fx, world, segment, elapsed):
        if segment["kind"] != TRANSFER or not segment.get("held") or world.held is None:
            return None
        if fx.held_time < fx.delays.get(self.name, math.inf):
            return None
        return self.act(fx, world, world.held)

    def act(self, fx: "Faults", world: "PhysicsWorld", body: str) -> FaultRecord:
        raise NotImplementedError


@register_fault
class Drop(_WhileHeld):
    """The held object is released while it is carried."""

    name = "drop"

    def act(self, fx, world, body):
        world.release()
        return fx.record(self.name, body, "released")


@register_fault
class Slip(_WhileHeld):
    """The grasp loosens: the object slides in the fingers."""

    name = "slip"

    def act(self, fx, world, body):
        distance = fx.rng.uniform(*SLIP_RANGE)
        world.loosen(distance)
        return fx.record(self.name, body, f"slipped {distance * 100:.1f} cm")


@register_fault
class Noise(FaultKind):
    """Joint tracking noise on the commanded targets while the reference moves (the spec's
    number is its std dev in rad); a reference at rest is tracked exactly, as a controller
    settles once its target stops."""

    name = "noise"
    value = "std"

    def eligible(self, skill: SkillContext) -> bool:
        return True

    def start(self, fx, world, skill):
        return fx.record(self.name, None, f"std {fx.spec.values[self.name]:g} rad on every joint target")

    def target(self, fx, q, value):
        return q + fx.rng.normal(0.0, value, len(q))


# ---------------------------------------------------------------------- the spec


@dataclass(frozen=True)
class FaultSpec:
    """Fault kind -> rate (``noise``: std dev in rad), and the most faults a run gets."""

    values: dict[str, float] = field(default_factory=dict)
    limit: int | None = None

    @classmethod
    def parse(cls, text: str | None) -> "FaultSpec":
        """``kind=value,...`` (and ``limit=N``); a bad item is a TampError naming it."""
        values: dict[str, float] = {}
        limit = None
        for item in (text or "").split(","):
            item = item.strip()
            if not item:
                continue
            name, sep, raw = item.partition("=")
            name = name.strip().lower()
            if not sep:
                raise TampError(f"bad fault spec item {item!r}: expected KIND=VALUE")
            try:
                number = float(raw)
            except ValueError:
                raise TampError(f"bad fault spec item {item!r}: {raw.strip()!r} is not a number") from None
            if name == "limit":
                if number < 0 or number != int(number):
                    raise TampError(f"bad fault spec item {item!r}: limit must be a whole number >= 0")
                limit = int(number)
                continue
            if name not in FAULT_KINDS:
                raise TampError(f"bad fault spec item {item!r}: {FAULT_KINDS.unknown(name).message}")
            kind = FAULT_KINDS.get(name)
            if not math.isfinite(number) or number < 0 or (kind.value == "rate" and number > 1):
                bound = "a probability in [0, 1]" if kind.value == "rate" else "a std dev >= 0 (rad)"
                raise TampError(f"bad fault spec item {item!r}: {name} must be {bound}")
            if name in values:
                raise TampError(f"bad fault spec item {item!r}: {name} given twice")
            values[name] = number
        return cls(values, limit)

    def __bool__(self) -> bool:
        return any(v > 0 for v in self.values.values())

    def __str__(self) -> str:
        items = [f"{k}={v:g}" for k, v in self.values.items()]
        return ",".join(items + ([f"limit={self.limit}"] if self.limit is not None else []))


# ---------------------------------------------------------------------- the injector


class Faults(Hooks):
    """Injects the faults of ``spec`` into a run; seeded, so a run with the same seed repeats.

    The executor calls :meth:`begin_skill` once its motion is planned (rates are drawn there,
    per kind), the policies call the hooks while the skill runs.
    """

    def __init__(self, spec: FaultSpec | None, seed: int) -> None:
        self.spec = spec or FaultSpec()
        self.rng = np.random.default_rng([int(seed), 0xFA17])  # its own stream: faults do not shift planning's samples
        self.records: list[FaultRecord] = []
        self.armed: list[FaultKind] = []
        self.delays: dict[str, float] = {}
        self.held_time = 0.0
        self._skill: SkillContext | None = None
        self._world: "PhysicsWorld | None" = None
        self._last_elapsed = 0.0
        self.running: list[FaultKind] = []  # whole-run kinds, started
        self._drawn: int | None = None  # the executed-skill index faults were last drawn for
        self._last_q: list[float] | None = None

    def _room(self) -> bool:
        return self.spec.limit is None or len(self.records) < self.spec.limit

    def record(self, kind: str, body: str | None, detail: str = "") -> FaultRecord:
        skill = self._skill
        return FaultRecord(kind, skill.index, str(skill.step), round(float(self._world.time), 4), body, detail)

    def _add(self, record: FaultRecord | None) -> bool:
        if record is None:
            return False
        self.records.append(record)
        return True

    def begin_skill(self, world: "PhysicsWorld", index: int, step: Step, motion: "SkillMotion", scene: Scene) -> bool:
        """Draw which faults act on the ``index``-th executed skill, and apply those that act
        at its start. True when one changed the world in view (the executor observes again
        and calls this once more for the same ``index``, which draws nothing new)."""
        self._skill, self._world = SkillContext(index, step, motion, scene), world
        self.held_time = 0.0
        if index == self._drawn:
            return False
        self._drawn = index
        self.armed, self.delays = [], {}
        seen = False
        for name, value in self.spec.values.items():
            kind = FAULT_KINDS.get(name)
            if value <= 0 or not self._room() or kind in self.running or not kind.eligible(self._skill):
                continue
            if kind.value != "rate":  # acts for the rest of the run
                if self._add(kind.start(self, world, self._skill)):
                    self.running.append(kind)
            elif self.rng.random() < value:
                if self._add(kind.start(self, world, self._skill)):
                    seen = seen or kind.seen
                else:
                    self.armed.append(kind)  # it acts later, during a tick
        return seen

    def segment_started(self, world, step, segment, index) -> None:
        self._last_elapsed = 0.0

    def tick(self, world, step, segment, elapsed) -> None:
        if segment["kind"] == TRANSFER and segment.get("held"):
            self.held_time += max(0.0, elapsed - self._last_elapsed)
        self._last_elapsed = elapsed
        for kind in list(self.armed):
            if self._room() and self._add(kind.tick(self, world, segment, elapsed)):
                self.armed.remove(kind)

    def arm_target(self, q: list[float]) -> list[float]:
        moving, self._last_q = q != self._last_q, list(q)
        if not moving or not self.running:
            return q
        target = np.asarray(q, dtype=float)
        for kind in self.running:
            target = kind.target(self, target, self.spec.values[kind.name])
        return [float(v) for v in target]

    def finish(self, success: bool) -> list[FaultRecord]:
        """Mark every fault recovered when the run reached the goal (they all came before its end)."""
        for record in self.records:
            record.recovered = success
        return self.records
