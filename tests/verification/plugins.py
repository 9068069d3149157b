"""Solvers for the audit tests, named as plugins (SPEC §7): `tests.verification.plugins:NAME`."""
from types import SimpleNamespace

import numpy as np

from paper_solver import solve


def correct(scenario):
    """The paper solver behind the plugin interface: an audit must find nothing."""
    r = solve(scenario)
    return SimpleNamespace(u=r.u, status=r.status, cost=r.cost, x=r.x)


def standing_still(scenario):
    """Claims convergence at u = 0: not stationary, and often wrong about the cost."""
    return SimpleNamespace(u=np.zeros((scenario.horizon, scenario.control_dim)), status="converged", cost=0.0)


def raises(scenario):
    raise RuntimeError("planted crash")


def hangs(scenario):
    import time
    time.sleep(3600)


def dies(scenario):
    import os
    os._exit(3)


def wrong_shape(scenario):
    return SimpleNamespace(u=np.zeros((scenario.horizon + 1, scenario.control_dim)), status="converged")


def returns_nan(scenario):
    u = np.zeros((scenario.horizon, scenario.control_dim))
    u[2, 0] = np.nan
    return SimpleNamespace(u=u, status="converged")


def unpicklable(scenario):
    r = solve(scenario)
    return SimpleNamespace(u=r.u, status=r.status, cost=lambda: 0.0)
