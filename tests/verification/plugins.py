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
