"""Rendering: captioned frames, and a camera that sees the whole robot in every pose of a plan."""

from __future__ import annotations

import numpy as np
import pybullet as p
from PIL import Image

import tamp
from tamp.sim.render import (
    CAPTION, HEIGHT, WIDTH, Camera, camera_matrices, caption_text, fit_camera, key_frames, render, world_bounds,
)
from tamp.sim.replay import replay
from tamp.sim.world import PyBulletWorld

from conftest import ROOT

TABLEENV = ROOT / "domains" / "tableenv"


def _task1():
    problem = tamp.load_problem(TABLEENV / "problems" / "task1-all-on-rack.pddl", tamp.load_domain(TABLEENV / "domain.pddl"))
    plan = tamp.plan(problem, "bfs", seed=0, time_limit=60)
    assert plan.solved, plan.reason
    return problem.initial_scene, plan


def test_every_robot_pose_is_inside_the_image(tmp_path):
    """PyBullet's own segmentation mask: the robot never touches the image border."""
    scene, plan = _task1()
    base = np.asarray(scene.robot.base.position, dtype=float)
    with PyBulletWorld(scene) as world:
        lo, hi = world_bounds(world, base)
        for _ in replay(world, plan.geometry):
            f_lo, f_hi = world_bounds(world, base)
            lo, hi = np.minimum(lo, f_lo), np.maximum(hi, f_hi)
        camera = fit_camera(lo, hi)
        view, proj = camera_matrices(camera)
        world.set_scene(scene)
        checked = 0
        for frame in [None, *replay(world, plan.geometry)]:
            if frame is not None and not frame.last:
                continue
            seg = np.asarray(p.getCameraImage(WIDTH, HEIGHT, view, proj, renderer=p.ER_TINY_RENDERER,
                                              physicsClientId=world.client)[4]).reshape(HEIGHT, WIDTH)  # fmt: skip
            robot = (seg & ((1 << 24) - 1)) == world.robot  # low 24 bits: the body id
            assert robot.sum() > 500  # the arm is in the picture ...
            border = np.concatenate([robot[0], robot[-1], robot[:, 0], robot[:, -1]])
            assert not border.any()  # ... and none of it is cut off
            checked += 1
    assert checked == 1 + sum(len(s["segments"]) for s in plan.geometry["steps"])


def test_frames_are_captioned_with_step_and_skill(tmp_path):
    scene, plan = _task1()
    assert caption_text(plan.geometry, None) == f"start: {len(plan)} steps"
    assert caption_text(plan.geometry, 0) == f"step 1/{len(plan)}: {plan.steps[0]}"
    frames = key_frames(scene, plan.geometry)
    assert all(f.size == (WIDTH, HEIGHT + CAPTION) for f in frames)
    band = np.asarray(frames[1])[:CAPTION]
    assert (band < 100).any() and (band > 250).mean() > 0.8  # dark text on a white band
    out = render(scene, plan.geometry, tmp_path / "task1.png")
    sheet = Image.open(out)
    assert sheet.size == (4 * WIDTH, -(-len(frames) // 4) * (HEIGHT + CAPTION))
