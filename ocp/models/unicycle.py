"""Unicycle (SPEC §1.1b, 2-D): state (x₁, x₂, θ), control (v, ω), explicit Euler of
x₁⁺ = x₁ + T v cos θ, x₂⁺ = x₂ + T v sin θ, θ⁺ = θ + T ω. A nonlinear instance of (2)
(the paper, Sec. II-C: models "which include vehicle orientations and angular speeds").

Planar velocity s = v (cos θ, sin θ) depends on u(k) and x(k): speed terms at k = 0…K-1.
Jacobians at (x(k), u(k)):
    f_x = [[1, 0, -T v sin θ], [0, 1, T v cos θ], [0, 0, 1]],
    f_u = [[T cos θ, 0], [T sin θ, 0], [0, T]].
"""
from __future__ import annotations

import math

import numpy as np
from numba import njit

from .base import CompiledModel, VehicleModel, no_checks, no_params

_JIT = dict(cache=True, nogil=True, error_model="numpy")   # not inline="always": numba's IR inliner trips on the branches


def heading_state(vehicle) -> np.ndarray:
    """x(0) = (x₁, x₂, θ(0)) of a model with a heading (unicycle, bicycle)."""
    return np.array(vehicle.x0 + (vehicle.heading0,), dtype=float)


# ---- NumPy (the evaluator)
def _step(x, u, dt, prm):
    v, omega, th = u[0], u[1], x[2]
    return np.array([x[0] + dt * v * math.cos(th), x[1] + dt * v * math.sin(th), th + dt * omega])


def _speed(x, u, prm):
    return u[0] * np.array([math.cos(x[2]), math.sin(x[2])])


# ---- compiled (paper solver)
@njit(**_JIT)
def _c_step(x, u, k, dt, prm):
    th, v = x[k, 2], u[k, 0]
    x[k + 1, 0] = x[k, 0] + dt * v * np.cos(th)
    x[k + 1, 1] = x[k, 1] + dt * v * np.sin(th)
    x[k + 1, 2] = th + dt * u[k, 1]


@njit(**_JIT)
def _c_vjp(x, u, k, dt, prm, lam, g):
    th, v = x[k, 2], u[k, 0]
    c, s = np.cos(th), np.sin(th)
    l0, l1, l2 = lam[k + 1, 0], lam[k + 1, 1], lam[k + 1, 2]
    lam[k, 0] += l0                                        # (17): f_xᵀλ
    lam[k, 1] += l1
    lam[k, 2] += dt * v * (c * l1 - s * l0) + l2
    g[k, 0] += dt * (c * l0 + s * l1)                      # (16): f_uᵀλ
    g[k, 1] += dt * l2


@njit(**_JIT)
def _c_speed(x, u, k, r, prm, i):
    th = x[k, 2]
    return u[k, 0] * (np.cos(th) if i == 0 else np.sin(th))


@njit(**_JIT)
def _c_speed_vjp(x, u, k, r, prm, i, ds, gx, gu):
    th, v = x[k, 2], u[k, 0]
    c, s = np.cos(th), np.sin(th)
    if i == 0:
        gu[k, 0] += ds * c
        gx[k, 2] -= ds * v * s
    else:
        gu[k, 0] += ds * s
        gx[k, 2] += ds * v * c


@njit(**_JIT)
def _c_desired(x, u, k, want, dt, prm):
    th = x[k, 2]
    d = np.arctan2(want[1], want[0]) - th
    err = np.arctan2(np.sin(d), np.cos(d))                 # heading error in (-π, π]
    speed = np.sqrt(want[0] * want[0] + want[1] * want[1])
    u[k, 0] = speed * max(np.cos(err), 0.0)                # go forward when facing the way
    u[k, 1] = err / dt                                     # turn towards it in one step


# ---- CasADi (reference), written apart from the above
def _ca_step(x, u, dt, prm):
    import casadi as ca
    return ca.vertcat(x[0] + dt * u[0] * ca.cos(x[2]), x[1] + dt * u[0] * ca.sin(x[2]), x[2] + dt * u[1])


def _ca_speed(x, u, prm):
    import casadi as ca
    return ca.vertcat(u[0] * ca.cos(x[2]), u[0] * ca.sin(x[2]))


def _ca_desired(x, want, dt, prm):
    import casadi as ca
    diff = ca.atan2(want[1], want[0]) - x[2]
    err = ca.atan2(ca.sin(diff), ca.cos(diff))
    return ca.vertcat(ca.norm_2(want) * ca.fmax(ca.cos(err), 0), err / dt)


def heading_fields(state, p):
    """`vehicle_fields` of a model with state (x₁, x₂, θ)."""
    return {"x0": (float(state[0]), float(state[1])), "heading0": float(state[2])}


UNICYCLE = VehicleModel(
    name="unicycle",
    state_dim=lambda p: 3,
    control_dim=lambda p: 2,
    space_dims=(2,),
    speed_in_control=True,
    speed_states=lambda p: (),
    effort_controls=lambda p: (1,),
    vehicle_keys=("heading0",),
    initial_state=heading_state,
    vehicle_fields=heading_fields,
    params=no_params,
    validate=no_checks,
    step=_step,
    speed=_speed,
    compiled=CompiledModel(_c_step, _c_vjp, _c_speed, _c_speed_vjp, _c_desired),
    casadi_step=_ca_step,
    casadi_speed=_ca_speed,
    casadi_desired=_ca_desired,
    is_linear=False,
    heading_index=2,
    state_labels=lambda p: ("theta",),
)
