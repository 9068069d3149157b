"""Double integrator (7),(9): position and speed state, acceleration control."""
from __future__ import annotations

import numpy as np

from .base import VehicleModel


def _matrices(p: int, dt: float) -> tuple[np.ndarray, np.ndarray]:
    eye = np.eye(p)
    zero = np.zeros((p, p))
    a = np.block([[eye, dt * eye], [zero, eye]])
    b = np.vstack([zero, dt * eye])
    return a, b


def _step(x: np.ndarray, u: np.ndarray, dt: float) -> np.ndarray:
    p = len(u)
    pos, speed = x[:p], x[p:]
    # (7): x(k+1) = x(k) + v(k) T ;  (9): v(k+1) = v(k) + a(k) T
    return np.concatenate([pos + speed * dt, speed + u * dt])


DOUBLE_INTEGRATOR = VehicleModel(
    name="double_integrator",
    state_dim=lambda p: 2 * p,
    speed_in_control=False,
    matrices=_matrices,
    step=_step,
    needs_initial_speed=True,
)
