"""A `Scenario` packed for the compiled kernels.

The kernels see only numbers (`ProblemData`): model matrices (A, B) of x(k+1) = A x(k) + B u(k),
the box (3), mission codes and parameters, and one row per obstacle. Packing happens once per
solve, outside the hot path, and is kept cheap because it is per-solve overhead in a rolling
horizon: `pack` gathers every number into one Python list and makes one array of it (numpy's
per-call overhead on tiny arrays cost more than the rest of the packing), and the compiled
`unpack` cuts that array into the named fields as views.

The space dimension p and the state dimension n enter as the lengths of the tuples `axes` and
`states`: lengths of tuples are constants of the compiled type, so the kernels' loops over axes
and states unroll, with one compiled specialisation per (p, n) (see `VARIANTS`).
"""
from __future__ import annotations

from functools import lru_cache
from typing import NamedTuple

import numpy as np
from numba import njit

from ocp import Scenario
from ocp.models import get_model

MISSION_CODES = {"move_along_axis": 0, "follow_trajectory": 1, "reach_point": 2}
ELLIPSOID, WALL = 0, 1
# The (model, p) pairs the project's scenarios can have; each is one compiled specialisation.
VARIANTS = (("single_integrator", 2), ("single_integrator", 3),
            ("double_integrator", 2), ("double_integrator", 3))


class ProblemData(NamedTuple):
    """Everything the kernels need, as arrays and scalars (shapes with K, n, m = p, N)."""

    K: int
    dt: float
    axes: tuple              # (0,) * p: len(axes) = p, a compile-time constant
    states: tuple            # (0,) * n: len(states) = n, a compile-time constant
    A: np.ndarray            # (n, n)
    B: np.ndarray            # (n, m)
    x0: np.ndarray           # (n,)
    lower: np.ndarray        # (m,) the box (3), the same at every k
    upper: np.ndarray        # (m,)
    speed_in_control: bool   # speed = u (single integrator) or x[p:2p] (double integrator)
    mission: int             # MISSION_CODES
    desired_speed: float
    weights: np.ndarray      # Mission 1: a_1…a_p; Mission 2: (a1, a2); Mission 3: (a,)
    start_axis1: float       # x_d(0) on axis 1, for the Mission 2 trajectory
    target: np.ndarray       # (p,), Mission 3
    smoothing: float         # eps of Mission 3
    control_weight: float    # a_u (double integrator)
    speed_lower: np.ndarray  # (p,) speed limits of SPEC §1.1 (double integrator), -inf: none
    speed_upper: np.ndarray  # (p,) +inf: none
    speed_penalty: float     # c of the penalty; 0: no speed limits
    obs_kind: np.ndarray     # (N,) ELLIPSOID | WALL
    obs_center: np.ndarray   # (N, p) c_j(0)
    obs_velocity: np.ndarray  # (N, p) w_j
    obs_inv_radii: np.ndarray  # (N, p) 1/rho_i
    obs_normal: np.ndarray   # (N, p)
    obs_offset: np.ndarray   # (N,)
    obs_inv_scale: np.ndarray  # (N,) 1/l


@lru_cache(maxsize=256)
def _model(name: str, p: int, dt: float) -> tuple[tuple, tuple, int, bool]:
    """(A row-major, B row-major, n, speed_in_control) of a model, as Python numbers; cached."""
    spec = get_model(name)
    a, b = spec.matrices(p, dt)
    a, b = np.asarray(a, dtype=float), np.asarray(b, dtype=float)
    return tuple(a.ravel().tolist()), tuple(b.ravel().tolist()), a.shape[0], spec.speed_in_control


def pack(scenario: Scenario) -> tuple:
    """`scenario` as the plain tuple the compiled entry points take (`unpack` names it).

    Layout: ``(K, dt, axes, states, speed_in_control, mission, desired_speed, start_axis1,
    smoothing, control_weight, speed_penalty, n_weights, n_obstacles, numbers)``, where `numbers`
    (float64) holds, in this order: A, B (row-major), x0, lower, upper, weights, target, the speed
    limits (lower, upper; p each, ±inf where none), then per field
    for all obstacles: centres, velocities, 1/radii, normals (N·p each), offsets, 1/scales,
    kinds (N each).
    """
    v, m = scenario.vehicle, scenario.mission
    p, K, dt = len(v.x0), scenario.horizon, scenario.dt
    a, b, n, speed_in_control = _model(v.model, p, dt)
    weights = m.weights
    if m.type == "move_along_axis" and len(weights) != p:  # [a1, a2]: a2 for every transverse axis
        weights = weights[:1] + weights[1:2] * (p - 1)
    inf = float("inf")
    numbers = [*a, *b, *v.x0, *(v.v0 if n > p else ()), *v.u_min, *v.u_max, *weights,
               *(m.target if m.target is not None else (0.0,) * p),
               *(v.v_min if v.v_min is not None else (-inf,) * p), *(v.v_max if v.v_max is not None else (inf,) * p)]
    centers, velocities, inv_radii, normals, offsets, inv_scales, kinds = [], [], [], [], [], [], []
    zeros = (0.0,) * p
    for o in scenario.obstacles:
        if o.shape == "wall":
            centers += zeros
            velocities += zeros
            inv_radii += (1.0,) * p
            normals += o.normal
            offsets.append(o.offset)
            inv_scales.append(1.0 / o.scale)
            kinds.append(WALL)
        else:
            centers += o.center
            velocities += o.velocity
            inv_radii += [1.0 / r for r in o.radii]
            normals += zeros
            offsets.append(0.0)
            inv_scales.append(1.0)
            kinds.append(ELLIPSOID)
    numbers += centers + velocities + inv_radii + normals + offsets + inv_scales + kinds
    start = m.trajectory_start if m.trajectory_start is not None else v.x0[0]
    return (K, float(dt), (0,) * p, (0,) * n, speed_in_control, MISSION_CODES[m.type],
            float(m.desired_speed), float(start), float(m.smoothing or 1.0), float(m.control_weight),
            float(v.speed_penalty) if v.speed_limited else 0.0, len(weights), len(kinds),
            np.array(numbers, dtype=np.float64))


@njit(cache=True, nogil=True, inline="always")
def unpack(packed) -> ProblemData:
    """The `ProblemData` of a `pack`ed tuple, its arrays views of the one `numbers` array."""
    (K, dt, axes, states, speed_in_control, mission, desired_speed, start_axis1, smoothing,
     control_weight, speed_penalty, n_weights, n_obs, numbers) = packed
    p, n = len(axes), len(states)
    o = 0
    A = numbers[o:o + n * n].reshape((n, n))
    o += n * n
    B = numbers[o:o + n * p].reshape((n, p))
    o += n * p
    x0 = numbers[o:o + n]
    o += n
    lower = numbers[o:o + p]
    o += p
    upper = numbers[o:o + p]
    o += p
    weights = numbers[o:o + n_weights]
    o += n_weights
    target = numbers[o:o + p]
    o += p
    speed_lower = numbers[o:o + p]
    o += p
    speed_upper = numbers[o:o + p]
    o += p
    center = numbers[o:o + n_obs * p].reshape((n_obs, p))
    o += n_obs * p
    velocity = numbers[o:o + n_obs * p].reshape((n_obs, p))
    o += n_obs * p
    inv_radii = numbers[o:o + n_obs * p].reshape((n_obs, p))
    o += n_obs * p
    normal = numbers[o:o + n_obs * p].reshape((n_obs, p))
    o += n_obs * p
    offset = numbers[o:o + n_obs]
    o += n_obs
    inv_scale = numbers[o:o + n_obs]
    o += n_obs
    kind = numbers[o:o + n_obs].astype(np.int64)
    return ProblemData(K, dt, axes, states, A, B, x0, lower, upper, speed_in_control, mission,
                       desired_speed, weights, start_axis1, target, smoothing, control_weight,
                       speed_lower, speed_upper, speed_penalty,
                       kind, center, velocity, inv_radii, normal, offset, inv_scale)
