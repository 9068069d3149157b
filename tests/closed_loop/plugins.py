"""Controllers for the closed-loop tests, named as plugins (SPEC §7): `tests.closed_loop.plugins:NAME`."""
from types import SimpleNamespace

import numpy as np


def straight_ahead(scenario):
    """Mission 1 at the desired speed, blind to every obstacle: it must be seen to collide."""
    u = np.zeros((scenario.horizon, scenario.control_dim))
    u[:, 0] = min(scenario.mission.desired_speed, scenario.vehicle.u_max[0])
    return SimpleNamespace(u=u, status="converged")


def raises(scenario):
    raise RuntimeError("planted crash")


def declares_failure(scenario):
    """The paper solver's plan, reported as a numerical error: a controller must not apply it."""
    from paper_solver import solve
    return SimpleNamespace(u=solve(scenario).u, status="numerical_error")
