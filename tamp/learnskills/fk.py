"""The Panda's forward kinematics to the tcp in torch: batched and differentiable.

Built from the chain :class:`tamp.geometry.robot.RobotModel` parses from the URDF: each
frame on the way from the root to the tcp is ``T_parent @ origin @ Rot(axis, q[qi])``
(rigid frames: no rotation; the fingers are folded into their origins, the tcp is
``panda_hand`` plus :data:`~tamp.geometry.robot.TCP_OFFSET`), with the model's base pose
in front. The rotation is Rodrigues' ``I + sin(q) K + (1 - cos(q)) K^2``, so gradients flow
to ``q`` through sin and cos only. The operational-space loss of the learned policies
(:mod:`tamp.learnskills.train`) runs its tcp points through this.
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
        batch = q.shape[:-1]
        dtype = q.dtype if q.is_floating_point() else torch.float32
        q = q.to(dtype)
        eye = torch.eye(3, dtype=dtype, device=q.device)
        out = self.origins[0].to(dtype).expand(*batch, 4, 4)
        for j, qi in enumerate(self.indices):
            angle = q[..., qi, None, None]
            skew = self.skew[j].to(dtype)
            rotation = eye + torch.sin(angle) * skew + (1.0 - torch.cos(angle)) * (skew @ skew)
            local = torch.zeros(*batch, 4, 4, dtype=dtype, device=q.device)
            local[..., :3, :3] = rotation
            local[..., 3, 3] = 1.0
            if j > 0:
                out = out @ self.origins[j].to(dtype)
            out = out @ local
        return out @ self.tail.to(dtype)

    def position(self, q: torch.Tensor) -> torch.Tensor:
        """(..., 3) tcp positions."""
        return self.forward(q)[..., :3, 3]


_CACHE: dict[int, TorchFK] = {}


def panda_fk() -> TorchFK:
    """The default Panda's tcp FK, built once."""
    if 0 not in _CACHE:
        _CACHE[0] = TorchFK()
    return _CACHE[0]
