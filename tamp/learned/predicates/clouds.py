"""Segmented point clouds of a scene, seen by three depth cameras.

The cameras: :data:`tamp.learned.skills.demos.CAMERA` ("front": beyond the table, looking
down over it at 50 degrees), :data:`SIDE` (low on the rack's side, -y, looking across the
table at 12 degrees) and :data:`WRIST` (on the hand, beside the fingers, looking at the
point between the fingertips). The side camera is there for ``under``: a box pushed under
the rack's top plate has no pixel in the front camera's image (measured on TableEnv
task2: 0 of 19200), while the side camera sees it between the rack's legs. The wrist
camera is there for ``inhand``: at ~1 cm per pixel the front camera hardly tells fingers
closed on a box (2.5 cm from its centre) from fingers open around it before the grasp
(4 cm); the wrist camera sees them at ~1.5 mm per pixel.

Rendering is :func:`tamp.learned.skills.demos.point_clouds` (depth image, segmentation mask,
unprojection), which renders with ``CAMERA`` only. Another view is that same camera
looking at the scene moved by the rigid transform ``T = V_front^-1 V_view`` (every body and
the robot's base; ``V``: the cameras' world-to-camera matrices), its points moved back by
``T^-1``: exactly what a camera at that view sees.

A :class:`Renderer` holds a kinematic :class:`~tamp.sim.world.PyBulletWorld` with a scene's
bodies and the robot and renders any scene of those bodies (poses, arm joints, finger
values): the frames of a replayed plan when building data, the scene read from the physics
world in Observe, so the learned classifiers see one renderer in training and in use.
"""

from __future__ import annotations

import json
from types import SimpleNamespace

import numpy as np

from tamp.geometry.robot import TCP_LINK, TCP_OFFSET
from tamp.geometry.scene import Scene
from tamp.geometry.transforms import Pose
from tamp.learned.skills.demos import CAMERA, point_clouds

HAND = "#robot"  # the robot's pixels (every link: the segmentation mask holds body ids), keyed like a body
SIDE = {"target": (0.5, -0.3, 0.05), "distance": 0.8, "yaw": 0.0, "pitch": -12.0}  # eye at (0.5, -1.08, 0.22)
#: The wrist camera in the tcp frame (z out between the fingertips, y the fingers' axis): eye, target, up.
WRIST = {"eye": (0.09, 0.0, -0.06), "target": (0.0, 0.0, 0.01), "up": (0.0, 0.0, -1.0)}
VIEWS = ("front", "wrist", "side")  # the wrist view right after the front one (see Renderer.clouds)
RENDER_POINTS = 2048  # pixels sampled per body and view (with replacement where it has fewer)


def cameras() -> dict:
    """The cameras (as JSON holds them): what a checkpoint was trained with and must be used with."""
    return json.loads(json.dumps({"views": list(VIEWS), "front": CAMERA, "side": SIDE, "wrist": WRIST}))


def _view(camera: dict) -> np.ndarray:
    """The world-to-camera matrix (4x4) of a camera given as CAMERA is."""
    from tamp.sim.bullet import pybullet as p

    flat = p.computeViewMatrixFromYawPitchRoll(camera["target"], camera["distance"], camera["yaw"], camera["pitch"],
                                               0, 2)  # fmt: skip
    return np.asarray(flat, dtype=np.float64).reshape(4, 4).T  # PyBullet's matrices are column-major


def _wrist_view(tcp: np.ndarray) -> np.ndarray:
    """The wrist camera's world-to-camera matrix (4x4) for the tcp's world transform ``tcp``."""
    from tamp.sim.bullet import pybullet as p

    eye = (tcp @ np.r_[WRIST["eye"], 1.0])[:3]
    target = (tcp @ np.r_[WRIST["target"], 1.0])[:3]
    up = tcp[:3, :3] @ np.asarray(WRIST["up"])
    flat = p.computeViewMatrix(eye.tolist(), target.tolist(), up.tolist())
    return np.asarray(flat, dtype=np.float64).reshape(4, 4).T


def view_transforms(tcp: np.ndarray | None = None) -> dict[str, np.ndarray]:
    """Per view, the transform T that moves the scene so the front camera sees it as that view's camera
    would (the wrist view needs the tcp's world transform ``tcp``)."""
    front = _view(CAMERA)
    out = {"front": np.eye(4), "side": np.linalg.inv(front) @ _view(SIDE)}
    if tcp is not None:
        out["wrist"] = np.linalg.inv(front) @ _wrist_view(tcp)
    return out


class Renderer:
    """A kinematic PyBullet world of ``scene``'s bodies and robot, rendering any scene of them."""

    def __init__(self, scene: Scene) -> None:
        from tamp.sim.world import PyBulletWorld

        self.world = PyBulletWorld(scene)
        self.names = list(self.world.bodies)
        self._target = SimpleNamespace(client=self.world.client, bodies={**self.world.bodies, HAND: self.world.robot})
        self._front_inverse = np.linalg.inv(_view(CAMERA))
        self._transforms = view_transforms()

    def close(self) -> None:
        self.world.close()

    def __enter__(self) -> "Renderer":
        return self

    def __exit__(self, *exc) -> None:
        self.close()

    def _place(self, scene: Scene, transform: np.ndarray, fingers) -> None:
        from tamp.sim.bullet import pybullet as p

        kw = {"physicsClientId": self.world.client}
        base = Pose.from_matrix(transform @ scene.robot.base.matrix())
        p.resetBasePositionAndOrientation(self.world.robot, base.position, base.quat, **kw)
        self.world.set_q(scene.robot.q)
        for joint, value in zip(self.world.fingers, fingers):
            p.resetJointState(self.world.robot, joint, float(value), **kw)
        for name in self.names:
            pose = Pose.from_matrix(transform @ scene.body(name).pose.matrix())
            p.resetBasePositionAndOrientation(self.world.bodies[name], pose.position, pose.quat, **kw)

    def clouds(self, scene: Scene, fingers, rng: np.random.Generator,
               points: int = RENDER_POINTS) -> dict[str, np.ndarray]:  # fmt: skip
        """Per body (and :data:`HAND` for the robot), its (n, 3) world points seen by any
        camera (n = 0: not seen). ``fingers``: the two finger joint values (m)."""
        names = self.names + [HAND]
        parts: dict[str, list[np.ndarray]] = {name: [] for name in names}
        for view in VIEWS:
            if view == "wrist":  # the front view placed the scene as it is: the tcp is where the scene has it
                tcp = self.world.link_pose(TCP_LINK) @ Pose((0.0, 0.0, TCP_OFFSET)).matrix()
                transform = self._front_inverse @ _wrist_view(tcp)
            else:
                transform = self._transforms[view]
            self._place(scene, transform, fingers)
            pts, seen = point_clouds(self._target, names, len(names), points, rng)
            back = np.linalg.inv(transform)
            for i, name in enumerate(names):
                if seen[i]:
                    parts[name].append(pts[i].astype(np.float64) @ back[:3, :3].T + back[:3, 3])
        return {name: (np.concatenate(v).astype(np.float32) if v else np.zeros((0, 3), np.float32))
                for name, v in parts.items()}  # fmt: skip
