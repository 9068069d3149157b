"""The interface every vehicle model provides: the general dynamics (2) x(k+1) = f[x(k), u(k)]
of SPEC §1.1/§1.1b, owned by the model.

A model is one `VehicleModel`. It says its dimensions, how a scenario's `vehicle` table becomes
x(0) and its parameters, and it carries three independent codings of the same equations, each
read by one consumer:

- NumPy (`step`, `speed`): the independent evaluator of J (`ocp.evaluator`), the closed loop;
- numba (`compiled`, a `CompiledModel`): the paper solver's simulation (2), costates (17)-(18)
  through the vector-Jacobian products (f_xᵀλ, f_uᵀλ) and gradient (16);
- CasADi (`casadi_step`, `casadi_speed`, `casadi_desired`): the IPOPT reference and the AD
  checks, written apart from the compiled code so that a mistake in one is caught by the other.

Conventions shared by every model: the position is ``x[:p]``; the planar velocity ``s`` (the
"speed" the missions read, SPEC §1.4) is a function of ``(x(k), u(k))`` at control stages
k = 0…K-1 when `speed_in_control`, else of the state ``x(k)`` alone at k = 1…K.
"""
from __future__ import annotations

from dataclasses import dataclass
from typing import Any, Callable

import numpy as np

# The optional keys of a scenario's [vehicle] table a model may take (SPEC §5).
VEHICLE_KEYS = ("v0", "heading0", "speed0", "wheelbase")


@dataclass(frozen=True)
class CompiledModel:
    """The model's numba-compiled functions, read by the paper solver's kernels.

    Every function takes the whole trajectory arrays ``x`` (K+1, n) and ``u`` (K, m), a stage
    index, the sample time ``dt`` and the model parameters ``prm`` (float64 array, `params`):

    - ``step(x, u, k, dt, prm)``: write x[k+1] = f(x[k], u[k]) (2);
    - ``vjp(x, u, k, dt, prm, lam, g)``: add f_x(k)ᵀ lam[k+1] into lam[k] (17) and
      f_u(k)ᵀ lam[k+1] into g[k] (16), the Jacobians taken at (x[k], u[k]);
    - ``speed(x, u, k, r, prm, i) -> float``: component i of the planar velocity s, from
      (x[k], u[k]) when `speed_in_control`, else from the state row x[r];
    - ``speed_vjp(x, u, k, r, prm, i, ds, gx, gu)``: add ds·∂s_i/∂x into gx (row k or r) and
      ds·∂s_i/∂u(k) into gu[k];
    - ``desired(x, u, k, want, dt, prm)``: write into u[k] the control that realises the desired
      planar velocity ``want`` (p,) from x[k] (the initial guess, Sec. III-B; not yet clipped).
    """

    step: Any
    vjp: Any
    speed: Any
    speed_vjp: Any
    desired: Any


@dataclass(frozen=True)
class VehicleModel:
    """A vehicle model x(k+1) = f[x(k), u(k)] (2).

    Attributes
    ----------
    name : str
        Registry name, as written in scenario files.
    state_dim, control_dim : callable
        ``state_dim(p) -> n``, ``control_dim(p) -> m`` for space dimension p.
    space_dims : tuple of int
        The space dimensions p the model is defined for.
    speed_in_control : bool
        Whether s depends on u(k) (speed terms at k = 0…K-1) or on x(k) only (k = 1…K), SPEC §1.4.
    speed_states : callable
        ``speed_states(p) -> tuple of int``: the state slots the speed limits of SPEC §1.1 act
        on (empty: the model takes no speed limits).
    effort_controls : callable
        ``effort_controls(p) -> tuple of int``: the controls the weight a_u acts on (SPEC §1.1b).
    vehicle_keys : tuple of str
        The optional keys of `VEHICLE_KEYS` the model takes.
    initial_state : callable
        ``initial_state(vehicle) -> ndarray (n,)``: x(0) from the validated vehicle.
    vehicle_fields : callable
        ``vehicle_fields(state, p) -> dict``: the vehicle fields that make x(0) = state (the
        inverse of `initial_state`, for re-planning from a measured state).
    params : callable
        ``params(vehicle) -> tuple of float``: the model parameters prm (e.g. the wheelbase).
    param_names : tuple of str
        Their names, one per entry of prm (the same length for every vehicle of the model).
    state_labels : callable
        ``state_labels(p) -> tuple of str``: names of the states after the position (columns
        of trajectory files), e.g. ``("theta", "v")``.
    validate : callable
        ``validate(vehicle) -> None``: model-specific checks; raises `ScenarioError`.
    step : callable
        NumPy ``step(x, u, dt, prm) -> x_next`` (2), for the evaluator and the closed loop.
    speed : callable
        NumPy ``speed(x, u, prm) -> s`` (p,).
    compiled : CompiledModel
        For the paper solver.
    casadi_step, casadi_speed, casadi_desired : callable
        CasADi ``casadi_step(x, u, dt, prm)``, ``casadi_speed(x, u, prm)`` and
        ``casadi_desired(x, want, dt, prm)`` (the control realising the planar velocity `want`).
    is_linear : bool
        f is linear in (x, u) (a convex QP is possible, SPEC §3).
    matrices : callable or None
        Linear models: ``matrices(p, dt) -> (A, B)`` with f = A x + B u (a test checks `step`).
    heading_index : int or None
        The state slot of the heading θ; None without one. A periodic state: the model's
        dynamics and every cost term must read it only through 2π-periodic functions (cos, sin,
        tan of a control), because the verifier's `consistency` check compares it modulo 2π (a
        heading reported wrapped is the same state). The plots draw it. A model whose formulas
        use θ itself must leave this None.
    """

    name: str
    state_dim: Callable[[int], int]
    control_dim: Callable[[int], int]
    space_dims: tuple[int, ...]
    speed_in_control: bool
    speed_states: Callable[[int], tuple[int, ...]]
    effort_controls: Callable[[int], tuple[int, ...]]
    vehicle_keys: tuple[str, ...]
    initial_state: Callable
    vehicle_fields: Callable
    params: Callable
    validate: Callable
    step: Callable
    speed: Callable
    compiled: CompiledModel
    casadi_step: Callable
    casadi_speed: Callable
    casadi_desired: Callable
    is_linear: bool
    matrices: Callable | None = None
    heading_index: int | None = None
    param_names: tuple[str, ...] = ()
    state_labels: Callable[[int], tuple[str, ...]] = lambda p: ()

    @property
    def needs_initial_speed(self) -> bool:
        """Whether the model has the speed-vector state v0 (the double integrator)."""
        return "v0" in self.vehicle_keys


def no_checks(vehicle) -> None:
    """`validate` of a model without model-specific checks."""


def no_params(vehicle) -> tuple:
    """`params` of a model without parameters."""
    return ()


def position_state(vehicle) -> np.ndarray:
    """`initial_state` of a model whose state is the position."""
    return np.array(vehicle.x0, dtype=float)
