"""The torch tcp FK against RobotModel.tcp, and its gradients."""

from __future__ import annotations

import numpy as np
import torch

from tamp.geometry.robot import RobotModel
from tamp.learned.skills.fk import TorchFK, panda_fk

torch.set_num_threads(1)


def test_matches_robot_model_on_random_configurations():
    model = RobotModel.load()
    rng = np.random.default_rng(7)
    qs = model.sample(rng, 64)
    fk = panda_fk()
    got = fk(torch.as_tensor(qs)).numpy()
    want = np.stack([model.tcp(q) for q in qs])
    assert got.shape == (64, 4, 4)
    assert np.abs(got - want).max() < 1e-5
    # float32 and extra batch axes too
    got32 = fk(torch.as_tensor(qs, dtype=torch.float32).reshape(8, 8, 7))
    assert got32.dtype == torch.float32 and got32.shape == (8, 8, 4, 4)
    assert np.abs(got32.reshape(64, 4, 4).numpy() - want).max() < 1e-5
    assert np.allclose(fk.position(torch.as_tensor(qs)).numpy(), want[:, :3, 3], atol=1e-5)


def test_gradients_check_in_float64():
    fk = TorchFK()
    q = torch.as_tensor(RobotModel.load().sample(np.random.default_rng(3), 3), dtype=torch.float64)
    q.requires_grad_(True)
    assert torch.autograd.gradcheck(lambda x: fk(x)[..., :3, :], (q,), eps=1e-6, atol=1e-6)


def test_position_gradient_is_the_jacobian():
    model = RobotModel.load()
    q = model.sample(np.random.default_rng(5), 1)[0]
    jac = torch.autograd.functional.jacobian(panda_fk().position, torch.as_tensor(q))
    assert np.allclose(jac.numpy(), model.jacobian(q)[:3], atol=1e-8)
