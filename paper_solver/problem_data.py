"""A `Scenario` packed into flat arrays for the compiled kernels.

The kernels see only numbers: model matrices (A, B) of x(k+1) = A x(k) + B u(k), mission codes
and parameters, and one row per obstacle. Packing happens once per solve, outside the hot path.
"""
from __future__ import annotations

from typing import NamedTuple

import numpy as np

from ocp import Scenario

MISSION_CODES = {"move_along_axis": 0, "follow_trajectory": 1, "reach_point": 2}
ELLIPSOID, WALL = 0, 1


class ProblemData(NamedTuple):
    """Everything the kernels need, as arrays and scalars (shapes with K, n, m, p, N)."""

    K: int
    p: int
    dt: float
    A: np.ndarray            # (n, n)
    B: np.ndarray            # (n, m)
    x0: np.ndarray           # (n,)
    lower: np.ndarray        # (K, m)
    upper: np.ndarray        # (K, m)
    speed_in_control: bool   # speed = u (single integrator) or x[p:2p] (double integrator)
    mission: int             # MISSION_CODES
    desired_speed: float
    weights: np.ndarray      # Mission 1: a_1…a_p; Mission 2: (a1, a2); Mission 3: (a,)
    start_axis1: float       # x_1(0), for the Mission 2 trajectory
    target: np.ndarray       # (p,), Mission 3
    smoothing: float         # eps of Mission 3
    control_weight: float    # a_u (double integrator)
    obs_kind: np.ndarray     # (N,) ELLIPSOID | WALL
    obs_center: np.ndarray   # (N, p) c_j(0)
    obs_velocity: np.ndarray  # (N, p) w_j
    obs_inv_radii: np.ndarray  # (N, p) 1/rho_i
    obs_normal: np.ndarray   # (N, p)
    obs_offset: np.ndarray   # (N,)
    obs_inv_scale: np.ndarray  # (N,) 1/l


def pack(scenario: Scenario) -> ProblemData:
    """Pack `scenario` for the kernels."""
    p, K = scenario.p, scenario.horizon
    a, b = scenario.model.matrices(p, scenario.dt)
    m = scenario.mission
    if m.type == "move_along_axis":
        weights = m.axis_weights(p)
    else:
        weights = np.asarray(m.weights, dtype=float)
    n_obs = len(scenario.obstacles)
    kind = np.zeros(n_obs, dtype=np.int64)
    center = np.zeros((n_obs, p))
    velocity = np.zeros((n_obs, p))
    inv_radii = np.ones((n_obs, p))
    normal = np.zeros((n_obs, p))
    offset = np.zeros(n_obs)
    inv_scale = np.ones(n_obs)
    for j, o in enumerate(scenario.obstacles):
        if o.is_wall:
            kind[j] = WALL
            normal[j] = o.normal
            offset[j] = o.offset
            inv_scale[j] = 1.0 / o.scale
        else:
            kind[j] = ELLIPSOID
            center[j] = o.center
            velocity[j] = o.velocity
            inv_radii[j] = 1.0 / np.asarray(o.radii)
    return ProblemData(
        K=K, p=p, dt=scenario.dt, A=np.ascontiguousarray(a, dtype=float),
        B=np.ascontiguousarray(b, dtype=float), x0=scenario.initial_state,
        lower=scenario.u_lower, upper=scenario.u_upper,
        speed_in_control=scenario.model.speed_in_control, mission=MISSION_CODES[m.type],
        desired_speed=m.desired_speed, weights=np.ascontiguousarray(weights, dtype=float),
        start_axis1=float(m.trajectory_start if m.trajectory_start is not None else scenario.vehicle.x0[0]),
        target=np.asarray(m.target if m.target is not None else np.zeros(p), dtype=float),
        smoothing=float(m.smoothing or 1.0), control_weight=m.control_weight,
        obs_kind=kind, obs_center=center, obs_velocity=velocity, obs_inv_radii=inv_radii,
        obs_normal=normal, obs_offset=offset, obs_inv_scale=inv_scale,
    )
