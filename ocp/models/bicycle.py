"""Kinematic bicycle, rear-axle reference, wheelbase L (SPEC §1.1b, 2-D): state (x₁, x₂, θ),
control (v, δ): x₁⁺ = x₁ + T v cos θ, x₂⁺ = x₂ + T v sin θ, θ⁺ = θ + T v tan(δ)/L, with
|δ| < π/2 in the box.

Planar velocity s = v (cos θ, sin θ): speed terms at k = 0…K-1. Jacobians at (x(k), u(k)):
    f_x = [[1, 0, -T v sin θ], [0, 1, T v cos θ], [0, 0, 1]],
    f_u = [[T cos θ, 0], [T sin θ, 0], [T tan δ / L, T v (1 + tan² δ) / L]].
"""
from __future__ import annotations

import math

import numpy as np
from numba import njit

from ..errors import ScenarioError
from .base import CompiledModel, VehicleModel

_JIT = dict(cache=True, nogil=True, error_model="numpy")   # not inline="always": numba's IR inliner trips on the branches


def _initial_state(vehicle) -> np.ndarray:
    return np.array(vehicle.x0 + (vehicle.heading0,), dtype=float)


def _params(vehicle) -> tuple:
    return (float(vehicle.wheelbase),)


def _validate(vehicle) -> None:
    if vehicle.wheelbase is None:
        raise ScenarioError("vehicle.wheelbase", "is required for the bicycle (L > 0)")
    if not vehicle.wheelbase > 0:
        raise ScenarioError("vehicle.wheelbase", f"is {vehicle.wheelbase}; L must be > 0")
    for key, value in (("vehicle.u_min", vehicle.u_min[1]), ("vehicle.u_max", vehicle.u_max[1])):
        if not abs(value) < math.pi / 2:
            raise ScenarioError(key, f"steering angle bound {key[8:]}[1] = {value}; |δ| must be < π/2")


# ---- NumPy (the evaluator)
def _step(x, u, dt, prm):
    v, delta, th = u[0], u[1], x[2]
    return np.array([x[0] + dt * v * math.cos(th), x[1] + dt * v * math.sin(th),
                     th + dt * v * math.tan(delta) / prm[0]])


def _speed(x, u, prm):
    return u[0] * np.array([math.cos(x[2]), math.sin(x[2])])


# ---- compiled (paper solver)
@njit(**_JIT)
def _c_step(x, u, k, dt, prm):
    th, v = x[k, 2], u[k, 0]
    x[k + 1, 0] = x[k, 0] + dt * v * np.cos(th)
    x[k + 1, 1] = x[k, 1] + dt * v * np.sin(th)
    x[k + 1, 2] = th + dt * v * np.tan(u[k, 1]) / prm[0]


@njit(**_JIT)
def _c_vjp(x, u, k, dt, prm, lam, g):
    th, v, t = x[k, 2], u[k, 0], np.tan(u[k, 1])
    c, s = np.cos(th), np.sin(th)
    l0, l1, l2 = lam[k + 1, 0], lam[k + 1, 1], lam[k + 1, 2]
    lam[k, 0] += l0                                        # (17): f_xᵀλ
    lam[k, 1] += l1
    lam[k, 2] += dt * v * (c * l1 - s * l0) + l2
    g[k, 0] += dt * (c * l0 + s * l1 + t * l2 / prm[0])   # (16): f_uᵀλ
    g[k, 1] += dt * v * (1.0 + t * t) * l2 / prm[0]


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
    d = np.arctan2(want[1], want[0]) - x[k, 2]
    err = np.arctan2(np.sin(d), np.cos(d))
    v = np.sqrt(want[0] * want[0] + want[1] * want[1]) * max(np.cos(err), 0.0)
    u[k, 0] = v
    # the steering angle that turns by err in one step at speed v: tan δ = err L / (v T)
    u[k, 1] = np.arctan(err * prm[0] / (v * dt)) if v > 1e-9 else 0.0


# ---- CasADi (reference), written apart from the above
def _ca_step(x, u, dt, prm):
    import casadi as ca
    return ca.vertcat(x[0] + dt * u[0] * ca.cos(x[2]), x[1] + dt * u[0] * ca.sin(x[2]),
                      x[2] + dt * u[0] * ca.tan(u[1]) / prm[0])


def _ca_speed(x, u, prm):
    import casadi as ca
    return ca.vertcat(u[0] * ca.cos(x[2]), u[0] * ca.sin(x[2]))


def _ca_desired(x, want, dt, prm):
    import casadi as ca
    diff = ca.atan2(want[1], want[0]) - x[2]
    err = ca.atan2(ca.sin(diff), ca.cos(diff))
    v = ca.norm_2(want) * ca.fmax(ca.cos(err), 0)
    return ca.vertcat(v, ca.if_else(v > 1e-9, ca.atan(err * prm[0] / (ca.fmax(v, 1e-9) * dt)), 0))


BICYCLE = VehicleModel(
    name="bicycle",
    state_dim=lambda p: 3,
    control_dim=lambda p: 2,
    space_dims=(2,),
    speed_in_control=True,
    speed_states=lambda p: (),
    effort_controls=lambda p: (1,),
    vehicle_keys=("heading0", "wheelbase"),
    initial_state=_initial_state,
    vehicle_fields=lambda state, p: {"x0": (float(state[0]), float(state[1])), "heading0": float(state[2])},
    params=_params,
    validate=_validate,
    step=_step,
    speed=_speed,
    compiled=CompiledModel(_c_step, _c_vjp, _c_speed, _c_speed_vjp, _c_desired),
    casadi_step=_ca_step,
    casadi_speed=_ca_speed,
    casadi_desired=_ca_desired,
    is_linear=False,
    heading_index=2,
    param_names=("wheelbase",),
    state_labels=lambda p: ("theta",),
)
