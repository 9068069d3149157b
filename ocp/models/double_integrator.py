"""Double integrator (7),(9): position and speed state (x, v), acceleration control a."""
from __future__ import annotations

import numpy as np
from numba import njit

from .base import CompiledModel, VehicleModel, no_checks, no_params

_JIT = dict(cache=True, nogil=True, error_model="numpy")   # small: LLVM inlines them (numba inlining cost compile time)


def _matrices(p: int, dt: float) -> tuple[np.ndarray, np.ndarray]:
    eye = np.eye(p)
    zero = np.zeros((p, p))
    a = np.block([[eye, dt * eye], [zero, eye]])
    b = np.vstack([zero, dt * eye])
    return a, b


def _step(x, u, dt, prm):
    p = len(u)
    pos, speed = x[:p], x[p:]
    # (7): x(k+1) = x(k) + v(k) T ;  (9): v(k+1) = v(k) + a(k) T
    return np.concatenate([pos + speed * dt, speed + u * dt])


def _speed(x, u, prm):
    p = len(x) // 2
    return np.asarray(x[p:2 * p], dtype=float)  # the speed state v


def _initial_state(vehicle) -> np.ndarray:
    return np.array(vehicle.x0 + vehicle.v0, dtype=float)


# ---- compiled (paper solver): f_x = [[I, T I], [0, I]], f_u = [[0], [T I]]
@njit(**_JIT)
def _c_step(x, u, k, dt, prm):
    p = u.shape[1]
    for i in range(p):
        x[k + 1, i] = x[k, i] + dt * x[k, p + i]           # (7)
        x[k + 1, p + i] = x[k, p + i] + dt * u[k, i]       # (9)


@njit(**_JIT)
def _c_vjp(x, u, k, dt, prm, lam, g):
    p = u.shape[1]
    for i in range(p):
        lam[k, i] += lam[k + 1, i]                                  # (17): λ_x
        lam[k, p + i] += dt * lam[k + 1, i] + lam[k + 1, p + i]     # (17): T λ_x + λ_v
        g[k, i] += dt * lam[k + 1, p + i]                           # (16): T λ_v


@njit(**_JIT)
def _c_speed(x, u, k, r, prm, i):
    return x[r, u.shape[1] + i]


@njit(**_JIT)
def _c_speed_vjp(x, u, k, r, prm, i, ds, gx, gu):
    gx[r, u.shape[1] + i] += ds


@njit(**_JIT)
def _c_desired(x, u, k, want, dt, prm):
    p = want.shape[0]
    for i in range(p):
        u[k, i] = (want[i] - x[k, p + i]) / dt   # reach the desired speed in one step


# ---- CasADi (reference)
def _ca_step(x, u, dt, prm):
    import casadi as ca
    p = u.shape[0]
    pos, speed = x[:p], x[p:2 * p]
    # (7): x(k+1) = x(k) + v(k) T ;  (9): v(k+1) = v(k) + a(k) T, the control is a(k)
    return ca.vertcat(pos + speed * dt, speed + u * dt)


def _ca_speed(x, u, prm):
    p = x.shape[0] // 2
    return x[p:2 * p]


def _ca_desired(x, want, dt, prm):
    p = want.shape[0]
    return (want - x[p:2 * p]) / dt


DOUBLE_INTEGRATOR = VehicleModel(
    name="double_integrator",
    state_dim=lambda p: 2 * p,
    control_dim=lambda p: p,
    space_dims=(2, 3),
    speed_in_control=False,
    speed_states=lambda p: tuple(range(p, 2 * p)),
    effort_controls=lambda p: tuple(range(p)),
    vehicle_keys=("v0",),
    initial_state=_initial_state,
    vehicle_fields=lambda state, p: {"x0": tuple(float(v) for v in state[:p]),
                                     "v0": tuple(float(v) for v in state[p:2 * p])},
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
    state_labels=lambda p: tuple(f"v{i + 1}" for i in range(p)),
)
