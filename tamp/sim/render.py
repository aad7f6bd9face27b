"""Key frames of a plan with PyBullet's offscreen renderer, saved as PNG (a strip) or GIF."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pybullet as p
from PIL import Image

from tamp.errors import TampError
from tamp.geometry.scene import Scene
from tamp.sim.replay import replay
from tamp.sim.world import PyBulletWorld

WIDTH, HEIGHT = 480, 360


def snapshot(world: PyBulletWorld, target=(0.45, 0.0, 0.1), distance=1.5, yaw=50.0, pitch=-35.0) -> np.ndarray:
    """An RGB image of the world (TinyRenderer: works without a display or GPU)."""
    view = p.computeViewMatrixFromYawPitchRoll(target, distance, yaw, pitch, 0, 2, physicsClientId=world.client)
    proj = p.computeProjectionMatrixFOV(50, WIDTH / HEIGHT, 0.05, 5.0, physicsClientId=world.client)
    _, _, rgba, _, _ = p.getCameraImage(WIDTH, HEIGHT, view, proj, renderer=p.ER_TINY_RENDERER, physicsClientId=world.client)
    return np.asarray(rgba, dtype=np.uint8).reshape(HEIGHT, WIDTH, 4)[:, :, :3]


def key_frames(scene: Scene, geometry: dict, every: int = 0) -> list[np.ndarray]:
    """The start, the end of every segment, and (with ``every`` > 0) every n-th waypoint."""
    with PyBulletWorld(scene) as world:
        frames = [snapshot(world)]
        for frame in replay(world, geometry):
            if frame.last or (every and frame.index % every == 0):
                frames.append(snapshot(world))
    return frames


def render(scene: Scene, geometry: dict, out: str | Path) -> Path:
    """Write ``out``: a GIF of the motion, or a PNG grid of the key frames."""
    out = Path(out)
    suffix = out.suffix.lower()
    if suffix not in (".png", ".gif"):
        raise TampError(f"cannot render to {out}: use a .png or .gif file name")
    if suffix == ".gif":
        frames = key_frames(scene, geometry, every=4)
        images = [Image.fromarray(f) for f in frames]
        images[0].save(out, save_all=True, append_images=images[1:], duration=80, loop=0)
        return out
    frames = key_frames(scene, geometry)
    columns = min(4, len(frames))
    rows = -(-len(frames) // columns)
    sheet = Image.new("RGB", (columns * WIDTH, rows * HEIGHT), "white")
    for i, frame in enumerate(frames):
        sheet.paste(Image.fromarray(frame), ((i % columns) * WIDTH, (i // columns) * HEIGHT))
    sheet.save(out)
    return out
