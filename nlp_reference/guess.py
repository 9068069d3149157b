"""The cold-start initial guess of the IPOPT reference: the desired motion, ignoring obstacles.

SPEC §2 step 1 (Sec. III-B): the vehicle moves at the mission's desired speed, projected onto
the control box. The model turns the desired planar velocity into a control
(`VehicleModel.casadi_desired`): single integrator u(k) = clip(v_des(k)); double integrator the
acceleration that reaches v_des(k) in one step, u(k) = clip((v_des(k) - v(k)) / T); the
unicycle-like models turn towards v_des(k). v_des is (v_d, 0, …) for
Missions 1-2, the velocity (x_d(k+1) - x_d(k)) / T of a Mission 2 polyline and the direction (13)
towards x_f for Mission 3, evaluated along the simulated
states. Built once per structure as a CasADi function of the parameters and the bounds.
"""
from __future__ import annotations

import casadi as ca
import numpy as np

from ocp import Scenario

from .cache import StructureCache
from .parameters import control_dim, mission_parts, model_params, parameter_layout, vehicle_model
from .symbolic import polyline_point, step

_GUESS_CACHE: StructureCache = StructureCache()  # LRU, `nlp_reference.cache`


def _desired_speed(mission, par: dict, p: int, pos, k: int):
    mission, n_waypoints = mission_parts(mission)
    if n_waypoints:   # the velocity of x_d over the step, along the polyline
        dt = par["dt"]
        return (polyline_point(par, p, (k + 1) * dt) - polyline_point(par, p, k * dt)) / dt
    if mission == "reach_point":
        to_target = par["target"] - pos
        return par["desired_speed"] * to_target / ca.sqrt(ca.sumsqr(to_target) + par["smoothing"] ** 2)  # (13)
    return ca.vertcat(par["desired_speed"], ca.DM.zeros(p - 1))  # (10), (12): along axis 1


def _guess_function(structure: tuple) -> ca.Function:
    if structure in _GUESS_CACHE:
        return _GUESS_CACHE[structure]
    model, mission, K, p, _shapes = structure
    m = control_dim(model, p)
    layout = parameter_layout(structure)
    P = ca.SX.sym("par", layout.size)
    lower = ca.SX.sym("lower", m, K)
    upper = ca.SX.sym("upper", m, K)
    par = layout.unpack(P)
    spec, prm = vehicle_model(model), model_params(par)
    x, controls, states = par["x0"], [], [par["x0"]]
    for k in range(K):
        v_des = _desired_speed(mission, par, p, x[:p], k)
        raw = spec.casadi_desired(x, v_des, par["dt"], prm)
        u = ca.fmin(ca.fmax(raw, lower[:, k]), upper[:, k])
        x = step(model, x, u, par["dt"], p, prm)
        controls.append(u)
        states.append(x)
    fn = ca.Function("desired_motion", [P, lower, upper], [ca.horzcat(*controls), ca.horzcat(*states)])
    _GUESS_CACHE[structure] = fn
    return fn


def desired_motion(scenario: Scenario, params: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """The desired-motion guess of `scenario` with parameter vector `params`.

    Returns
    -------
    u : ndarray, shape (K, m)
    x : ndarray, shape (K+1, n), ``x[0] = x(0)``
    """
    U, X = _guess_function(scenario.structure)(params, scenario.u_lower.T, scenario.u_upper.T)
    return np.asarray(U).T.copy(), np.asarray(X).T.copy()
