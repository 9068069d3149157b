"""Single integrator (7)-(8): position state, speed control."""
from __future__ import annotations

import numpy as np

from .base import VehicleModel


def _matrices(p: int, dt: float) -> tuple[np.ndarray, np.ndarray]:
    return np.eye(p), dt * np.eye(p)


def _step(x: np.ndarray, u: np.ndarray, dt: float) -> np.ndarray:
    return x + u * dt  # (7): x(k+1) = x(k) + v(k) T


SINGLE_INTEGRATOR = VehicleModel(
    name="single_integrator",
    state_dim=lambda p: p,
    speed_in_control=True,
    matrices=_matrices,
    step=_step,
    needs_initial_speed=False,
)
