"""The OCP of SPEC §1 in CasADi symbols.

This is the reference's own model of the problem: the dynamics (2) are the vehicle model's
CasADi coding (`VehicleModel.casadi_step`, `casadi_speed`, written apart from the model's
compiled code the paper solver runs), the mission terms (10), (12), (13)-(14) and the obstacle
penalties (4)-(6), (11), (15) straight from SPEC §1.2-§1.4. Nothing here is shared with the
paper solver, so a modelling mistake in one is caught by the other. Two users:

- the multiple-shooting NLP (`nlp_reference.ipopt`), through `step` and `cost_expression`;
- `single_shooting(scenario)`: J(u) with x simulated from u, and its exact gradient and Hessian
  by CasADi AD, an independent check of the paper solver's gradient (16) and of second order.

All functions are built once per problem structure and cached; the numbers enter as the
parameter vector of `nlp_reference.parameters`.
"""
from __future__ import annotations

import contextlib
import math
import time
from dataclasses import dataclass, field

import casadi as ca
import numpy as np

from ocp import Scenario

from .cache import StructureCache
from .parameters import (ParameterLayout, control_dim, mission_parts, model_params, parameter_layout,
                         parameter_values, state_dim, vehicle_model)

# Distance to a bound below which (19) treats a control as at that bound: an interior-point
# solution sits about mu/lambda inside an active bound, not exactly on it. Treating a control
# within this distance as at its bound hides at most a decrease of ACTIVE_BOUND_TOL·|g| in J.
ACTIVE_BOUND_TOL = 1e-6


# ---------------------------------------------------------------- dynamics (2)
def speed_in_control(model: str) -> bool:
    """Whether the planar velocity s depends on the control (speed terms at k = 0…K-1)."""
    return vehicle_model(model).speed_in_control


def step(model: str, x, u, dt, p: int, prm=None):
    """x(k+1) = f(x(k), u(k)) (2) for `model`, as CasADi expressions (shapes (n,1), (m,1));
    `prm` the model parameters (``par["model_params"]``; None for a model without any)."""
    return vehicle_model(model).casadi_step(x, u, dt, prm)


_JACOBIAN_CACHE: dict[tuple, ca.Function] = {}


def _jacobian_function(model: str, p: int) -> ca.Function:
    key = (model, p)
    if key not in _JACOBIAN_CACHE:
        spec = vehicle_model(model)
        n, m, n_prm = spec.state_dim(p), spec.control_dim(p), len(spec.param_names)
        x, u, dt, prm = ca.SX.sym("x", n), ca.SX.sym("u", m), ca.SX.sym("dt"), ca.SX.sym("prm", n_prm)
        f = spec.casadi_step(x, u, dt, prm if n_prm else None)
        _JACOBIAN_CACHE[key] = ca.Function("f_jacobians", [x, u, dt, prm], [ca.jacobian(f, x), ca.jacobian(f, u)])
    return _JACOBIAN_CACHE[key]


def stage_jacobians(scenario: Scenario, x, u) -> tuple[np.ndarray, np.ndarray]:
    """The Jacobians f_x(k), f_u(k) of (2) at (x(k), u(k)), k = 0…K-1, by CasADi AD of the
    model's CasADi step (the costates (17)-(18) of a given u need them).

    Parameters
    ----------
    x : array_like, shape (K+1, n) or (K, n)
        x(0) … (only the first K rows are used).
    u : array_like, shape (K, m)

    Returns
    -------
    fx : ndarray, shape (K, n, n)
    fu : ndarray, shape (K, n, m)
    """
    K, n, m = scenario.horizon, scenario.state_dim, scenario.control_dim
    fn = _jacobian_function(scenario.vehicle.model, scenario.p).map(K)
    prm = np.asarray(scenario.model.params(scenario.vehicle), dtype=float)
    X, U = np.asarray(x, dtype=float)[:K].T, np.asarray(u, dtype=float).T
    fx, fu = fn(X, U, scenario.dt, np.tile(prm.reshape(-1, 1), (1, K)))
    # map() stacks the K results side by side: (n, K*n) and (n, K*m)
    fx = np.asarray(fx).reshape(n, K, n).transpose(1, 0, 2)
    fu = np.asarray(fu).reshape(n, K, m).transpose(1, 0, 2)
    return fx, fu


# ---------------------------------------------------------------- cost J of SPEC §1.2
class BuildTimeLimit(Exception):
    """A symbolic build went past the deadline of `build_deadline` (a solve's time limit)."""


_DEADLINE = [math.inf]   # time.monotonic() by which the symbolic build in progress must be done


@contextlib.contextmanager
def build_deadline(seconds: float):
    """Within it, the stage loops of the symbolic builds raise `BuildTimeLimit` once `seconds`
    have passed: the build of a large NLP (about 1 ms per stage and obstacle here) counts
    against a solve's wall-time limit like the solve itself."""
    previous = _DEADLINE[0]
    _DEADLINE[0] = min(previous, time.monotonic() + seconds)
    try:
        yield
    finally:
        _DEADLINE[0] = previous


def _check_deadline() -> None:
    if time.monotonic() > _DEADLINE[0]:
        raise BuildTimeLimit


def _obstacle_penalty(kind: str, par: dict, key: str, pos, k: int):
    """psi_j(k) = exp(-gamma_j(k)) of SPEC §1.3 (Sec. V form of (11))."""
    if kind == "wall":
        gamma = (ca.dot(par[f"{key}.normal"], pos) - par[f"{key}.offset"]) / par[f"{key}.scale"]
    else:
        center = par[f"{key}.center"] + par[f"{key}.velocity"] * (k * par["dt"])  # (15)
        r = (pos - center) / par[f"{key}.radii"]
        gamma = ca.sumsqr(r) - 1  # (4)-(6): ellipse/ellipsoid, disc/sphere with equal radii
    return ca.exp(-gamma)


def _speed_term(mission: str, par: dict, p: int, pos, speed):
    """The speed part of Mission 1 (10) or Mission 3 (13)-(14); None for Mission 2."""
    if mission == "move_along_axis":
        desired = ca.vertcat(par["desired_speed"], ca.DM.zeros(p - 1))
        return ca.dot(par["weights"], (speed - desired) ** 2)  # (10)
    if mission == "reach_point":
        to_target = par["target"] - pos
        v_desired = par["desired_speed"] * to_target / ca.sqrt(ca.sumsqr(to_target) + par["smoothing"] ** 2)  # (13)
        return par["weights"][0] * ca.sumsqr(speed - v_desired)  # (14)
    return None


def _trajectory_term(par: dict, p: int, pos, k: int):
    """Mission 2 (12): a1 ||x(k) - x_d(k)||² + a2 d[x(k)]², x_d(k) = [start + v_d k T, 0, …]."""
    x_desired = ca.vertcat(par["trajectory_start"] + par["desired_speed"] * k * par["dt"], ca.DM.zeros(p - 1))
    distance_sq = ca.sumsqr(pos[1:p])  # d[x]²: squared distance to axis 1
    return par["weights"][0] * ca.sumsqr(pos - x_desired) + par["weights"][1] * distance_sq


def polyline_point(par: dict, p: int, t):
    """x_d(t) on the Mission 2 polyline (SPEC §1.4): P_0 + Σ_i clip((t - t_i)/(t_{i+1} - t_i), 0, 1)
    (P_{i+1} - P_i), i.e. linear interpolation between the bracketing waypoints, P_0 before t_0
    and P_{n-1} after t_{n-1} (the times strictly increase)."""
    times, points = par["waypoint_times"], par["waypoints"]
    n = times.shape[0]
    P = [points[i * p:(i + 1) * p] for i in range(n)]
    x_desired = P[0]
    for i in range(n - 1):
        share = ca.fmin(ca.fmax((t - times[i]) / (times[i + 1] - times[i]), 0), 1)
        x_desired = x_desired + share * (P[i + 1] - P[i])
    return x_desired


def _polyline_term(par: dict, p: int, pos, k: int):
    """Mission 2 (12) along the polyline: a1 ||x(k) - x_d(k)||² + a2 d[x(k)]², d[x]² the minimum
    over the segments of the squared point-segment distance (`ca.fmin`: not smooth where the
    nearest segment switches; AD differentiates the active one)."""
    times, points = par["waypoint_times"], par["waypoints"]
    P = [points[i * p:(i + 1) * p] for i in range(times.shape[0])]
    distance_sq = None
    for a, b in zip(P[:-1], P[1:]):
        e = b - a
        tau = ca.fmin(ca.fmax(ca.dot(pos - a, e) / ca.fmax(ca.sumsqr(e), 1e-300), 0), 1)
        segment_sq = ca.sumsqr(pos - a - tau * e)
        distance_sq = segment_sq if distance_sq is None else ca.fmin(distance_sq, segment_sq)
    x_desired = polyline_point(par, p, k * par["dt"])
    return par["weights"][0] * ca.sumsqr(pos - x_desired) + par["weights"][1] * distance_sq


def _speed_limit_penalty(par: dict, speed):
    """SPEC §1.1: c Σ_i (max(0, v_i - v_max,i)² + max(0, v_min,i - v_i)²), a smooth penalty on
    the model's speed states."""
    over = ca.fmax(0, speed - par["speed_upper"])
    under = ca.fmax(0, par["speed_lower"] - speed)
    return par["speed_penalty"] * (ca.sumsqr(over) + ca.sumsqr(under))


def cost_expression(structure: tuple, states: list, controls: list, par: dict):
    """J of SPEC §1.2 as a CasADi expression.

    Parameters
    ----------
    structure : tuple
        `Scenario.structure`.
    states : list of K+1 CasADi column vectors (n, 1)
        x(0) … x(K); x(0) is normally ``par["x0"]``.
    controls : list of K CasADi column vectors (m, 1)
        u(0) … u(K-1).
    par : dict
        The named parameter pieces (`ParameterLayout.unpack`).

    Returns
    -------
    J : CasADi scalar
        Control-dependent terms at k = 0…K-1 plus state-only terms at k = 1…K.
    """
    model, mission, K, p, shapes = structure
    mission, n_waypoints = mission_parts(mission)
    spec = vehicle_model(model)
    prm = model_params(par)
    terms = []
    if spec.speed_in_control:
        # s(x(k), u(k)) (single integrator: u(k); unicycle, bicycle: v(k)(cos θ, sin θ)), a control
        # term at k = 0…K-1.
        speed_at = [(k, states[k][:p], spec.casadi_speed(states[k], controls[k], prm)) for k in range(K)]
    else:
        # s(x(k)) (double integrator: the speed state; unicycle_acc: v(k)(cos θ, sin θ)), a state
        # term at k = 1…K (SPEC §1.4).
        speed_at = [(k, states[k][:p], spec.casadi_speed(states[k], None, prm)) for k in range(1, K + 1)]
    effort = list(spec.effort_controls(p))
    if effort:   # a_u Σ over the model's effort controls (SPEC §1.1b)
        terms += [par["control_weight"] * ca.sumsqr(controls[k][effort] if len(effort) < controls[k].shape[0]
                                                     else controls[k]) for k in range(K)]
    slots = list(spec.speed_states(p))
    if slots:
        terms += [_speed_limit_penalty(par, states[k][slots]) for k in range(1, K + 1)]
    for _k, pos, speed in speed_at:
        term = _speed_term(mission, par, p, pos, speed)
        if term is not None:
            terms.append(term)
    for k in range(1, K + 1):
        _check_deadline()
        pos = states[k][:p]
        if mission == "follow_trajectory":
            terms.append(_polyline_term(par, p, pos, k) if n_waypoints else _trajectory_term(par, p, pos, k))
        terms += [_obstacle_penalty(kind, par, f"obstacles[{j}]", pos, k) for j, kind in enumerate(shapes)]
    return ca.sum1(ca.vertcat(*terms)) if terms else ca.SX(0)


def rollout(structure: tuple, u_flat, par: dict) -> list:
    """x(0) … x(K) simulated from the flat controls by (2); list of K+1 CasADi columns."""
    model, _mission, K, p, _shapes = structure
    m = control_dim(model, p)
    states = [par["x0"]]
    for k in range(K):
        _check_deadline()
        states.append(step(model, states[k], u_flat[k * m:(k + 1) * m], par["dt"], p, model_params(par)))
    return states


# ---------------------------------------------------------------- single shooting J(u)
@dataclass
class _ShootingFunctions:
    """The CasADi functions of one structure (the Hessian built on first use)."""

    layout: ParameterLayout
    cost: ca.Function          # (u_flat, par) -> J
    cost_gradient: ca.Function  # (u_flat, par) -> (J, dJ/du)
    states: ca.Function        # (u_flat, par) -> X, shape (n, K+1)
    u: ca.SX = field(repr=False)
    par: ca.SX = field(repr=False)
    J: ca.SX = field(repr=False)
    hessian_columns: ca.Function | None = None

    def get_hessian(self) -> ca.Function:
        """(u_flat, par, V) -> H V, exact: forward-over-reverse AD, one Hessian-vector product
        per column of V. The dense symbolic Hessian (`ca.hessian`) of a K = 100 structure with
        15 obstacles took 3.5 s to build and 220 MB (2.4 million instructions); this takes
        0.06 s and evaluates H in 40 ms, the same to 2e-16."""
        if self.hessian_columns is None:
            n = self.u.shape[0]
            v = ca.SX.sym("v", n)
            hv = ca.Function("hess_J_times", [self.u, self.par, v], [ca.jtimes(ca.gradient(self.J, self.u), self.u, v)])
            self.hessian_columns = hv.map("hess_J", "serial", n, [0, 1], [])   # u and par shared by the columns
        return self.hessian_columns


_SHOOTING_CACHE: StructureCache = StructureCache()  # LRU, `nlp_reference.cache`


def _shooting_functions(structure: tuple) -> _ShootingFunctions:
    if structure in _SHOOTING_CACHE:
        return _SHOOTING_CACHE[structure]
    model, _mission, K, p, _shapes = structure
    m = control_dim(model, p)
    layout = parameter_layout(structure)
    u = ca.SX.sym("u", K * m)
    P = ca.SX.sym("par", layout.size)
    par = layout.unpack(P)
    states = rollout(structure, u, par)
    controls = [u[k * m:(k + 1) * m] for k in range(K)]
    J = cost_expression(structure, states, controls, par)
    fns = _ShootingFunctions(
        layout=layout,
        cost=ca.Function("J", [u, P], [J]),
        cost_gradient=ca.Function("J_grad", [u, P], [J, ca.gradient(J, u)]),
        states=ca.Function("rollout", [u, P], [ca.horzcat(*states)]),
        u=u, par=P, J=J,
    )
    _SHOOTING_CACHE[structure] = fns
    return fns


def clear_shooting_cache() -> None:
    """Forget every cached single-shooting function (the next call rebuilds)."""
    _SHOOTING_CACHE.clear()


class SingleShooting:
    """J(u) of one scenario, x simulated from x(0), with exact AD derivatives.

    Controls are accepted as shape (K, m) or flattened row-major, shape (K*m,)
    (``u.reshape(-1)``: u(0) first).
    """

    def __init__(self, scenario: Scenario, params: np.ndarray | None = None):
        self.scenario = scenario
        self._fns = _shooting_functions(scenario.structure)
        self._par = parameter_values(scenario) if params is None else np.asarray(params, dtype=float)
        self._shape = (scenario.horizon, scenario.control_dim)

    def _flat(self, u) -> np.ndarray:
        u = np.asarray(u, dtype=float)
        K, m = self._shape
        if u.shape not in ((K, m), (K * m,)):
            raise ValueError(f"u has shape {u.shape}; expected (K, m) = ({K}, {m}) or ({K * m},)")
        return u.reshape(-1)

    def cost(self, u) -> float:
        """J(u) of SPEC §1.2."""
        return float(self._fns.cost(self._flat(u), self._par))

    def gradient(self, u) -> np.ndarray:
        """dJ/du, shape (K, m): the gradient (16) by reverse-mode AD."""
        _, g = self._fns.cost_gradient(self._flat(u), self._par)
        return np.asarray(g).reshape(self._shape)

    def hessian(self, u) -> np.ndarray:
        """d²J/du², shape (K*m, K*m), rows and columns in ``u.reshape(-1)`` order."""
        n = self._shape[0] * self._shape[1]
        return np.asarray(self._fns.get_hessian()(self._flat(u), self._par, np.eye(n)))

    def states(self, u) -> np.ndarray:
        """x(0) … x(K) simulated by (2) from u, shape (K+1, n)."""
        return np.asarray(self._fns.states(self._flat(u), self._par)).T.copy()

    def projected_gradient(self, u, active_tol: float = ACTIVE_BOUND_TOL) -> np.ndarray:
        """The projected gradient (19), shape (K, m).

        A component is zero where u_i(k) is within `active_tol` of its upper bound and
        g_i(k) < 0, or of its lower bound and g_i(k) > 0; otherwise it is g_i(k).
        """
        u = self._flat(u).reshape(self._shape)
        g = self.gradient(u)
        at_upper = (u >= self.scenario.u_upper - active_tol) & (g < 0)
        at_lower = (u <= self.scenario.u_lower + active_tol) & (g > 0)
        return np.where(at_upper | at_lower, 0.0, g)


def single_shooting(scenario: Scenario) -> SingleShooting:
    """The single-shooting cost J(u) of `scenario` with its AD gradient and Hessian.

    The CasADi functions are built once per `scenario.structure` and cached; each call only
    assembles the scenario's parameter vector.

    Returns
    -------
    SingleShooting
        ``cost(u) -> float``, ``gradient(u) -> ndarray (K, m)``,
        ``hessian(u) -> ndarray (K*m, K*m)``, ``states(u) -> ndarray (K+1, n)``,
        ``projected_gradient(u) -> ndarray (K, m)``.
    """
    state_dim(scenario.vehicle.model, scenario.p)  # a model without dynamics here: clear error
    return SingleShooting(scenario)
