"""Key frames of a plan with PyBullet's offscreen renderer, saved as PNG (a grid) or GIF.

Every frame is captioned with its step number and skill, and under it the task (the
instruction, else the goal); every movable body is labelled with its name. The camera keeps
its direction and is placed, once per plan, where it sees every body and every pose the robot
takes in it.
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

import numpy as np
from tamp.sim.bullet import pybullet as p
from PIL import Image, ImageDraw, ImageFont

from tamp.errors import TampError
from tamp.geometry.scene import Scene
from tamp.sim.replay import replay
from tamp.sim.world import PyBulletWorld

WIDTH, HEIGHT = 480, 360


FOV = 50.0  # vertical field of view, degrees
CAPTION = 40  # px: the white band above each frame that carries its caption (two lines)
MARGIN = 1.08  # room around the fitted bounds


@dataclass(frozen=True)
class Camera:
    target: tuple[float, float, float]
    distance: float
    yaw: float = 50.0
    pitch: float = -35.0


def camera_matrices(camera: Camera) -> tuple[list[float], list[float]]:
    """PyBullet's view and projection matrices (column-major, as getCameraImage takes them)."""
    view = p.computeViewMatrixFromYawPitchRoll(camera.target, camera.distance, camera.yaw, camera.pitch, 0, 2)
    proj = p.computeProjectionMatrixFOV(FOV, WIDTH / HEIGHT, 0.05, 2 * camera.distance + 5.0)
    return view, proj


def snapshot(world: PyBulletWorld, camera: Camera) -> np.ndarray:
    """An RGB image of the world (TinyRenderer: works without a display or GPU)."""
    view, proj = camera_matrices(camera)
    _, _, rgba, _, _ = p.getCameraImage(WIDTH, HEIGHT, view, proj, renderer=p.ER_TINY_RENDERER, physicsClientId=world.client)
    return np.asarray(rgba, dtype=np.uint8).reshape(HEIGHT, WIDTH, 4)[:, :, :3]


def world_bounds(world: PyBulletWorld, base: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """The axis-aligned box around every robot link and body as they stand now, except the
    support under the robot's ``base`` (a 1.6 m table would leave the robot a speck)."""
    c = world.client
    boxes = [p.getAABB(world.robot, link, physicsClientId=c) for link in range(-1, p.getNumJoints(world.robot, physicsClientId=c))]
    for body in world.bodies.values():
        lo, hi = p.getAABB(body, physicsClientId=c)
        under_base = lo[0] <= base[0] <= hi[0] and lo[1] <= base[1] <= hi[1] and hi[2] <= base[2] + 0.02
        if not under_base:
            boxes.append((lo, hi))
    return np.min([b[0] for b in boxes], axis=0), np.max([b[1] for b in boxes], axis=0)


def fit_camera(lo: np.ndarray, hi: np.ndarray, yaw: float = 50.0, pitch: float = -35.0) -> Camera:
    """The camera looking at the box's centre from ``yaw``/``pitch``, just far enough away
    that all eight corners fall inside the image."""
    target = (lo + hi) / 2
    view = np.array(p.computeViewMatrixFromYawPitchRoll(target.tolist(), 1.0, yaw, pitch, 0, 2)).reshape(4, 4).T
    corners = np.array([[x, y, z, 1.0] for x in (lo[0], hi[0]) for y in (lo[1], hi[1]) for z in (lo[2], hi[2])])
    eye = corners @ view.T  # camera frame at distance 1: x right, y up, looking along -z
    tan_v = np.tan(np.radians(FOV) / 2)
    tan_h = tan_v * WIDTH / HEIGHT
    # Moving the camera back by d - 1 shifts every corner's depth by that much: a corner fits
    # when its depth -z + (d - 1) is at least |x| / tan_h and |y| / tan_v.
    need = np.maximum(np.abs(eye[:, 0]) * MARGIN / tan_h, np.abs(eye[:, 1]) * MARGIN / tan_v) + eye[:, 2] + 1.0
    return Camera(tuple(target.tolist()), float(max(need.max(), 0.3)), yaw, pitch)


def _font() -> ImageFont.ImageFont:
    try:
        return ImageFont.load_default(size=15)
    except TypeError:  # Pillow < 10.1: the fixed bitmap font
        return ImageFont.load_default()


def labels(world: PyBulletWorld, camera: Camera, fixed: frozenset = frozenset()) -> list[tuple[str, float, float]]:
    """(name, x, y): where each body but the ``fixed`` ones appears in the image, above its top."""
    view, proj = (np.array(m).reshape(4, 4).T for m in camera_matrices(camera))
    out = []
    for name, body in world.bodies.items():
        if name in fixed:
            continue
        lo, hi = p.getAABB(body, physicsClientId=world.client)
        clip = proj @ view @ np.array([(lo[0] + hi[0]) / 2, (lo[1] + hi[1]) / 2, hi[2], 1.0])
        if clip[3] > 0:
            x, y = clip[0] / clip[3], clip[1] / clip[3]
            out.append((name, (x + 1) / 2 * WIDTH, (1 - y) / 2 * HEIGHT - 12))
    return out


def captioned(frame: np.ndarray, text: str, title: str = "", names=()) -> Image.Image:
    """``frame`` under a white band with ``text`` and ``title`` (grey, cut to fit), each of
    ``names`` ((name, x, y), :func:`labels`) written where it points."""
    image = Image.new("RGB", (WIDTH, HEIGHT + CAPTION), "white")
    image.paste(Image.fromarray(frame), (0, CAPTION))
    draw, font = ImageDraw.Draw(image), _font()
    draw.text((6, 2), text, fill=(20, 20, 20), font=font)
    if title:
        while len(title) > 4 and draw.textlength(title, font=font) > WIDTH - 12:
            title = title[: -5].rstrip() + "..."
        draw.text((6, 20), title, fill=(90, 90, 90), font=font)
    placed: list[tuple[float, float, float]] = []  # (x0, x1, y) of the labels drawn
    for name, x, y in sorted(names, key=lambda n: -n[2]):
        width = draw.textlength(name, font=font)
        x = min(max(2.0, x - width / 2), WIDTH - width - 2)
        while any(x < b and a < x + width and abs(y - top) < 15 for a, b, top in placed):
            y -= 15  # above the label it would cover
        placed.append((x, x + width, y))
        draw.text((x, CAPTION + max(0.0, y)), name, fill=(10, 10, 10), font=font, stroke_width=2,
                  stroke_fill=(255, 255, 255))  # fmt: skip
    return image


def task_title(problem) -> str:
    """What a picture says the task is: the instruction, else the goal."""
    return problem.instruction or f"goal: {problem.goal}"


def caption_text(geometry: dict, step: int | None) -> str:
    """``step 2/6: (place red rack)``; ``start: 6 steps`` for the first frame (``step`` None)."""
    steps = geometry["steps"]
    if step is None:
        return f"start: {len(steps)} steps"
    entry = steps[step]
    return f"step {step + 1}/{len(steps)}: {entry.get('step') or entry['skill']}"


def key_frames(scene: Scene, geometry: dict, every: int = 0, title: str = "") -> list[Image.Image]:
    """The start, the end of every segment, and (with ``every`` > 0) every n-th waypoint,
    each captioned with its step and skill, and ``title``; the bodies labelled."""
    def wanted(frame) -> bool:
        return frame.last or bool(every and frame.index % every == 0)

    base = np.asarray(scene.robot.base.position, dtype=float)
    with PyBulletWorld(scene) as world:
        # First pass: the bounds of everything over the frames drawn, so the camera frames them all.
        lo, hi = world_bounds(world, base)
        for frame in replay(world, geometry):
            if wanted(frame):
                f_lo, f_hi = world_bounds(world, base)
                lo, hi = np.minimum(lo, f_lo), np.maximum(hi, f_hi)
    camera = fit_camera(lo, hi)
    fixed = frozenset(n for n, b in scene.bodies.items() if not b.movable)
    with PyBulletWorld(scene) as world:  # a fresh world: fingers and bodies as at the start
        frames = [captioned(snapshot(world, camera), caption_text(geometry, None), title, labels(world, camera, fixed))]
        for frame in replay(world, geometry):
            if wanted(frame):
                text = f"{caption_text(geometry, frame.step)}, {frame.kind}"
                frames.append(captioned(snapshot(world, camera), text, title, labels(world, camera, fixed)))
    return frames


Shot = tuple  # (arm q, finger values, {body: (position, quaternion)}, caption)


def scene_shot(scene: Scene, fingers, caption: str) -> Shot:
    """A :data:`Shot` of ``scene`` as it stands, the fingers at ``fingers``."""
    return scene.robot.q, fingers, {n: (b.pose.position, b.pose.quat) for n, b in scene.bodies.items()}, caption


def shot_frames(scene: Scene, shots: list[Shot], title: str = "") -> list[Image.Image]:
    """Each shot drawn in ``scene``'s world, captioned (and ``title``), the bodies labelled; the
    camera fitted once to them all."""
    base = np.asarray(scene.robot.base.position, dtype=float)
    with PyBulletWorld(scene) as world:
        lo, hi = world_bounds(world, base)
        for q, fingers, poses, _ in shots:
            world.pose_all(q, fingers, poses)
            f_lo, f_hi = world_bounds(world, base)
            lo, hi = np.minimum(lo, f_lo), np.maximum(hi, f_hi)
        camera = fit_camera(lo, hi)
        fixed = frozenset(n for n, b in scene.bodies.items() if not b.movable)
        frames = []
        for q, fingers, poses, caption in shots:
            world.pose_all(q, fingers, poses)
            frames.append(captioned(snapshot(world, camera), caption, title, labels(world, camera, fixed)))
    return frames


def save_frames(frames: list[Image.Image], out: Path, fps: float) -> Path:
    """``frames`` as a GIF at ``fps`` (``out`` ends in .gif), else as a PNG grid, 4 a row."""
    if out.suffix.lower() == ".gif":
        frames[0].save(out, save_all=True, append_images=frames[1:], duration=round(1000 / fps), loop=0)
        return out
    columns = min(4, len(frames))
    height = HEIGHT + CAPTION
    sheet = Image.new("RGB", (columns * WIDTH, -(-len(frames) // columns) * height), "white")
    for i, frame in enumerate(frames):
        sheet.paste(frame, ((i % columns) * WIDTH, (i // columns) * height))
    sheet.save(out)
    return out


def render(scene: Scene, geometry: dict, out: str | Path, title: str = "") -> Path:
    """Write ``out``: a GIF of the motion, or a PNG grid of the key frames (``title``: the task,
    :func:`task_title`, under every caption)."""
    out = Path(out)
    suffix = out.suffix.lower()
    if suffix not in (".png", ".gif"):
        raise TampError(f"cannot render to {out}: use a .png or .gif file name")
    if suffix == ".gif":  # the motion, every 4th waypoint, at 12.5 frames a second
        return save_frames(key_frames(scene, geometry, every=4, title=title), out, fps=12.5)
    return save_frames(key_frames(scene, geometry, title=title), out, fps=1.0)
