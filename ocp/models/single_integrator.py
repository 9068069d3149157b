"""Single integrator (7)-(8): position state, speed control, x(k+1) = x(k) + v(k) T."""
from __future__ import annotations

import numpy as np
from numba import njit

from .base import CompiledModel, VehicleModel, no_checks, no_params, position_state

_JIT = dict(cache=True, nogil=True, error_model="numpy")   # small: LLVM inlines them (numba inlining cost compile time)


def _matrices(p: int, dt: float) -> tuple[np.ndarray, np.ndarray]:
    return np.eye(p), dt * np.eye(p)


def _step(x, u, dt, prm):
    return x + u * dt  # (7): x(k+1) = x(k) + v(k) T


def _speed(x, u, prm):
    return np.asarray(u, dtype=float)  # the control is the speed


# ---- compiled (paper solver): f_x = I, f_u = T I
@njit(**_JIT)
def _c_step(x, u, k, dt, prm):
    for i in range(x.shape[1]):
        x[k + 1, i] = x[k, i] + dt * u[k, i]        # (7)


@njit(**_JIT)
def _c_vjp(x, u, k, dt, prm, lam, g):
    for i in range(x.shape[1]):
        lam[k, i] += lam[k + 1, i]                 # (17): f_xᵀλ = λ
        g[k, i] += dt * lam[k + 1, i]              # (16): f_uᵀλ = T λ


@njit(**_JIT)
def _c_speed(x, u, k, r, prm, i):
    return u[k, i]


@njit(**_JIT)
def _c_speed_vjp(x, u, k, r, prm, i, ds, gx, gu):
    gu[k, i] += ds


@njit(**_JIT)
def _c_desired(x, u, k, want, dt, prm):
    for i in range(want.shape[0]):
        u[k, i] = want[i]


# ---- CasADi (reference)
def _ca_step(x, u, dt, prm):
    return x + u * dt  # (7): x(k+1) = x(k) + v(k) T, the control is the speed v(k)


def _ca_speed(x, u, prm):
    return u


def _ca_desired(x, want, dt, prm):
    return want


SINGLE_INTEGRATOR = VehicleModel(
    name="single_integrator",
    state_dim=lambda p: p,
    control_dim=lambda p: p,
    space_dims=(2, 3),
    speed_in_control=True,
    speed_states=lambda p: (),
    effort_controls=lambda p: (),
    vehicle_keys=(),
    initial_state=position_state,
    vehicle_fields=lambda state, p: {"x0": tuple(float(v) for v in state[:p])},
    params=no_params,
    validate=no_checks,
    step=_step,
    speed=_speed,
    compiled=CompiledModel(_c_step, _c_vjp, _c_speed, _c_speed_vjp, _c_desired),
    casadi_step=_ca_step,
    casadi_speed=_ca_speed,
    casadi_desired=_ca_desired,
    is_linear=True,
    matrices=_matrices,
)
