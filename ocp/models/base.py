"""The interface every vehicle model provides."""
from __future__ import annotations

from dataclasses import dataclass
from typing import Callable

import numpy as np


@dataclass(frozen=True)
class VehicleModel:
    """A linear time-invariant vehicle model ``x(k+1) = A x(k) + B u(k)``.

    Attributes
    ----------
    name : str
        Registry name, as written in scenario files.
    state_dim : callable
        ``state_dim(p) -> n`` for space dimension `p`.
    speed_in_control : bool
        True when the vehicle speed is the control (single integrator); False when it is the
        state slice ``x[p:2p]`` (double integrator). Mission speed terms follow it (SPEC §1.4).
    matrices : callable
        ``matrices(p, dt) -> (A, B)``, shapes (n, n) and (n, p): used by the compiled solver.
    step : callable
        ``step(x, u, dt) -> x_next``, the model written out as in the paper: used by the
        independent evaluator. Must equal ``A @ x + B @ u`` (a test checks it).
    needs_initial_speed : bool
        Whether a scenario must give ``vehicle.v0``.
    """

    name: str
    state_dim: Callable[[int], int]
    speed_in_control: bool
    matrices: Callable[[int, float], tuple[np.ndarray, np.ndarray]]
    step: Callable[[np.ndarray, np.ndarray, float], np.ndarray]
    needs_initial_speed: bool
