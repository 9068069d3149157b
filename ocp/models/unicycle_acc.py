"""Car-like unicycle with speed as a state (SPEC §1.1b, 2-D): state (x₁, x₂, θ, v), control
(a, ω): x₁⁺ = x₁ + T v cos θ, x₂⁺ = x₂ + T v sin θ, θ⁺ = θ + T ω, v⁺ = v + T a.

Planar velocity s = v (cos θ, sin θ) is a state function: speed terms at k = 1…K; the optional
speed limits of SPEC §1.1 act on v. Jacobians at (x(k), u(k)):
    f_x = [[1, 0, -T v sin θ, T cos θ], [0, 1, T v cos θ, T sin θ], [0, 0, 1, 0], [0, 0, 0, 1]],
    f_u = [[0, 0], [0, 0], [0, T], [T, 0]].
"""
from __future__ import annotations

import math

import numpy as np
from numba import njit

from .base import CompiledModel, VehicleModel, no_checks, no_params

_JIT = dict(cache=True, nogil=True, error_model="numpy")   # not inline="always": numba's IR inliner trips on the branches


def _initial_state(vehicle) -> np.ndarray:
    return np.array(vehicle.x0 + (vehicle.heading0, vehicle.speed0), dtype=float)


# ---- NumPy (the evaluator)
def _step(x, u, dt, prm):
    th, v = x[2], x[3]
    return np.array([x[0] + dt * v * math.cos(th), x[1] + dt * v * math.sin(th), th + dt * u[1], v + dt * u[0]])


def _speed(x, u, prm):
    return x[3] * np.array([math.cos(x[2]), math.sin(x[2])])


# ---- compiled (paper solver)
@njit(**_JIT)
def _c_step(x, u, k, dt, prm):
    th, v = x[k, 2], x[k, 3]
    x[k + 1, 0] = x[k, 0] + dt * v * np.cos(th)
    x[k + 1, 1] = x[k, 1] + dt * v * np.sin(th)
    x[k + 1, 2] = th + dt * u[k, 1]
    x[k + 1, 3] = v + dt * u[k, 0]


@njit(**_JIT)
def _c_vjp(x, u, k, dt, prm, lam, g):
    th, v = x[k, 2], x[k, 3]
    c, s = np.cos(th), np.sin(th)
    l0, l1, l2, l3 = lam[k + 1, 0], lam[k + 1, 1], lam[k + 1, 2], lam[k + 1, 3]
    lam[k, 0] += l0                                        # (17): f_xᵀλ
    lam[k, 1] += l1
    lam[k, 2] += dt * v * (c * l1 - s * l0) + l2
    lam[k, 3] += dt * (c * l0 + s * l1) + l3
    g[k, 0] += dt * l3                                     # (16): f_uᵀλ
    g[k, 1] += dt * l2


@njit(**_JIT)
def _c_speed(x, u, k, r, prm, i):
    th = x[r, 2]
    return x[r, 3] * (np.cos(th) if i == 0 else np.sin(th))


@njit(**_JIT)
def _c_speed_vjp(x, u, k, r, prm, i, ds, gx, gu):
    th, v = x[r, 2], x[r, 3]
    c, s = np.cos(th), np.sin(th)
    if i == 0:
        gx[r, 3] += ds * c
        gx[r, 2] -= ds * v * s
    else:
        gx[r, 3] += ds * s
        gx[r, 2] += ds * v * c


@njit(**_JIT)
def _c_desired(x, u, k, want, dt, prm):
    d = np.arctan2(want[1], want[0]) - x[k, 2]
    err = np.arctan2(np.sin(d), np.cos(d))
    speed = np.sqrt(want[0] * want[0] + want[1] * want[1]) * max(np.cos(err), 0.0)
    u[k, 0] = (speed - x[k, 3]) / dt                       # reach the desired speed in one step
    u[k, 1] = err / dt


# ---- CasADi (reference), written apart from the above
def _ca_step(x, u, dt, prm):
    import casadi as ca
    return ca.vertcat(x[0] + dt * x[3] * ca.cos(x[2]), x[1] + dt * x[3] * ca.sin(x[2]),
                      x[2] + dt * u[1], x[3] + dt * u[0])


def _ca_speed(x, u, prm):
    import casadi as ca
    return ca.vertcat(x[3] * ca.cos(x[2]), x[3] * ca.sin(x[2]))


def _ca_desired(x, want, dt, prm):
    import casadi as ca
    diff = ca.atan2(want[1], want[0]) - x[2]
    err = ca.atan2(ca.sin(diff), ca.cos(diff))
    return ca.vertcat((ca.norm_2(want) * ca.fmax(ca.cos(err), 0) - x[3]) / dt, err / dt)


UNICYCLE_ACC = VehicleModel(
    name="unicycle_acc",
    state_dim=lambda p: 4,
    control_dim=lambda p: 2,
    space_dims=(2,),
    speed_in_control=False,
    speed_states=lambda p: (3,),
    effort_controls=lambda p: (0, 1),
    vehicle_keys=("heading0", "speed0"),
    initial_state=_initial_state,
    vehicle_fields=lambda state, p: {"x0": (float(state[0]), float(state[1])), "heading0": float(state[2]),
                                     "speed0": float(state[3])},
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
    state_labels=lambda p: ("theta", "v"),
)
