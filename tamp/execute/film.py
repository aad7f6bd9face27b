"""A film of an execution for ``tamp execute --render``'s GIF: the arm, the fingers and every
body every :data:`EVERY` seconds of simulated time, each shot captioned with the skill
running. Key frames (one per observation) show where a skill ended; a film shows how.
"""

from __future__ import annotations

from dataclasses import dataclass, field

EVERY = 0.2  # simulated s between shots: played at FPS, twice real time
FPS = 10  # frames a second of the GIF


@dataclass(frozen=True)
class Shot:
    sim_time: float
    caption: str
    q: list[float]
    fingers: list[float]
    poses: dict[str, tuple[tuple, tuple]]  # body -> (position, quaternion)


@dataclass
class Film:
    """Shots taken by :meth:`take` as the physics steps (``PhysicsWorld.film``)."""

    every: float = EVERY
    caption: str = "start"
    shots: list[Shot] = field(default_factory=list)
    due: float = 0.0

    def take(self, world) -> None:
        """A shot of ``world`` (a :class:`~tamp.execute.physics.PhysicsWorld`), when one is due."""
        if world.time + 1e-9 < self.due:
            return
        self.due = world.time + self.every
        poses = {}
        for name in world.bodies:
            pose = world.pose(name)  # one PyBullet query a body
            poses[name] = (pose.position, pose.quat)
        self.shots.append(Shot(round(float(world.time), 4), self.caption, world.q(), world.fingers(), poses))


def fault_notes(faults, sim_time: float, shown: float = 2.0) -> str:
    """The faults injected in the ``shown`` s before ``sim_time``, named: ``fault: slip (red)``."""
    recent = [f for f in faults if 0.0 <= sim_time - f.sim_time <= shown]
    return "; ".join(f"fault: {f.kind}" + (f" ({f.body})" if f.body else "") for f in recent)


def film_shots(result) -> list[tuple]:
    """An :class:`~tamp.execute.result.ExecutionResult`'s film as the renderer's shots, each
    captioned with the skill running, the sim time and the faults of the last 2 s, then a
    second on the end with how the run ended."""
    from tamp.sim.render import scene_shot

    def caption(shot: Shot) -> str:
        notes = fault_notes(result.faults, shot.sim_time)
        return f"{shot.caption}  (t = {shot.sim_time:.1f} s)" + (f"  {notes}" if notes else "")

    end = result.key_frames[-1]
    ending = "goal reached" if result.success else f"{result.status}: {result.reason}"
    shots = [(s.q, s.fingers, s.poses, caption(s)) for s in result.film]
    return shots + [scene_shot(end.scene, end.fingers, f"end (t = {end.sim_time:.1f} s): {ending}")] * FPS
