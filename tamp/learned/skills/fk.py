"""The Panda's forward kinematics to the tcp in torch: batched and differentiable.

Built from the chain :class:`tamp.geometry.robot.RobotModel` parses from the URDF: each
frame on the way from the root to the tcp is ``T_parent @ origin @ Rot(axis, q[qi])``
(rigid frames: no rotation; the fingers are folded into their origins, the tcp is
``panda_hand`` plus :data:`~tamp.geometry.robot.TCP_OFFSET`), with the model's base pose
in front. The rotation is Rodrigues' ``I + sin(q) K + (1 - cos(q)) K^2``, so gradients flow
to ``q`` through sin and cos only. The operational-space loss of the learned policies
(:mod:`tamp.learned.skills.train`) runs its tcp points through this.
"""

from __future__ import annotations

import numpy as np
import torch

from tamp.geometry.robot import TCP, RobotModel


class TorchFK(torch.nn.Module):
    """``forward(q)``: (..., 7) joint values -> (..., 4, 4) tcp transforms, in ``q``'s dtype.

    The chain's constants are buffers (float64), so ``.to()`` moves them with the module.
    """

    def __init__(self, model: RobotModel | None = None) -> None:
        super().__init__()
        model = model or RobotModel.load()
        frames = model._frames
        chain: list[int] = []
        i = model.link_index[TCP]
        while i >= 0:  # tcp up to the root
            chain.append(i)
            i = frames[i].parent
        chain.reverse()
        # Fold runs of rigid frames into the next joint's origin: T = pre @ Rot(axis_k, q_k) per joint.
        origins, axes, indices = [], [], []
        pending = model.base.matrix()
        for i in chain:
            f = frames[i]
            pending = pending @ f.origin
            if f.qi >= 0:
                origins.append(pending)
                axes.append(f.axis / np.linalg.norm(f.axis))
                indices.append(f.qi)
                pending = np.eye(4)
        self.dof = len(model.arm_joints)
        k = np.zeros((len(axes), 3, 3))
        for j, (x, y, z) in enumerate(axes):
            k[j] = [[0.0, -z, y], [z, 0.0, -x], [-y, x, 0.0]]
        self.register_buffer("origins", torch.as_tensor(np.array(origins)))  # (J, 4, 4)
        self.register_buffer("skew", torch.as_tensor(k))  # (J, 3, 3)
        self.register_buffer("tail", torch.as_tensor(pending))  # (4, 4): last joint -> tcp
        self.indices = indices

    def forward(self, q: torch.Tensor) -> torch.Tensor:
        if q.shape[-1] != self.dof:
            raise ValueError(f"expected joint values of shape (..., {self.dof}), got {tuple(q.shape)}")
        dtype = q.dtype if q.is_floating_point() else torch.float32
        q = q.to(dtype)
        origins, skew, tail = self.origins.to(dtype), self.skew.to(dtype), self.tail.to(dtype)
        eye = torch.eye(3, dtype=dtype, device=q.device)
        # Rotation and translation apart: a joint's rotation leaves the translation as it is.
        rotation = origins[0, :3, :3].expand(*q.shape[:-1], 3, 3)
        position = origins[0, :3, 3].expand(*q.shape[:-1], 3)
        for j, qi in enumerate(self.indices):
            if j > 0:
                position = position + (rotation @ origins[j, :3, 3, None])[..., 0]
                rotation = rotation @ origins[j, :3, :3]
            angle = q[..., qi, None, None]
            k = skew[j]
            rotation = rotation @ (eye + torch.sin(angle) * k + (1.0 - torch.cos(angle)) * (k @ k))
        position = position + (rotation @ tail[:3, 3, None])[..., 0]
        rotation = rotation @ tail[:3, :3]
        bottom = torch.tensor([0.0, 0.0, 0.0, 1.0], dtype=dtype, device=q.device).expand(*q.shape[:-1], 1, 4)
        return torch.cat([torch.cat([rotation, position[..., None]], dim=-1), bottom], dim=-2)

    def position(self, q: torch.Tensor) -> torch.Tensor:
        """(..., 3) tcp positions."""
        return self.forward(q)[..., :3, 3]


_CACHE: dict[int, TorchFK] = {}


def panda_fk() -> TorchFK:
    """The default Panda's tcp FK, built once."""
    if 0 not in _CACHE:
        _CACHE[0] = TorchFK()
    return _CACHE[0]
