"""The paper solver's compiled single-shooting cost J(u) and its gradient (16) as one callable,
for other optimizers on the same problem (e.g. ``scipy.optimize.minimize(..., jac=True)``).

The scenario is packed once; each call is one compiled simulation (2), cost and costate pass
(16)-(18), with no per-call packing.
"""
from __future__ import annotations

import numpy as np
from numba import njit

from ocp import Scenario

from .jit_options import ENTRY
from .kernels import evaluate
from .problem_data import pack, tag_of, unpack


@njit(**ENTRY)
def _cost_and_gradient_flat(tag, packed, u_flat, x, lam, g_flat):
    """J(u) and g = dJ/du by (16)-(18) for the controls u_flat = u.reshape(-1) (row-major)."""
    d = unpack(tag, packed)
    m = len(d.controls)
    u = u_flat.reshape((d.K, m))
    g = g_flat.reshape((d.K, m))
    return evaluate(d, u, x, g, lam, True)  # x by (2), J, g by (16)-(18)


class Objective:
    """``fun(u_flat) -> (J, g_flat)``: the cost of SPEC §1.2 and its gradient (16), compiled.

    Parameters
    ----------
    scenario : Scenario

    Notes
    -----
    ``u_flat`` has shape (K*m,), ``u.reshape(-1)`` (u(0) first). The gradient returned is a new
    array on every call (optimizers may keep it). ``nfev`` counts the calls.
    """

    def __init__(self, scenario: Scenario):
        self.scenario = scenario
        self.shape = (scenario.horizon, scenario.control_dim)
        self._data = pack(scenario)
        self._tag = tag_of(scenario)
        n = scenario.state_dim
        self._x = np.empty((scenario.horizon + 1, n))
        self._lam = np.empty((scenario.horizon + 1, n))
        self.nfev = 0

    def __call__(self, u_flat) -> tuple[float, np.ndarray]:
        u = np.ascontiguousarray(u_flat, dtype=float)
        if u.shape != (self.shape[0] * self.shape[1],):
            raise ValueError(f"u_flat has shape {u.shape}; expected ({self.shape[0] * self.shape[1]},)")
        g = np.empty(u.shape[0])
        self.nfev += 1
        return _cost_and_gradient_flat(self._tag, self._data, u, self._x, self._lam, g), g


def objective(scenario: Scenario) -> Objective:
    """The compiled single-shooting ``fun(u_flat) -> (J, dJ/du_flat)`` of `scenario`."""
    return Objective(scenario)
