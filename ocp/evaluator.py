"""The independent judge of costs: J(u) of SPEC §1.2 in plain NumPy.

Written for clarity, not speed, and sharing no code with the solver kernels: the states come
from each model's own `step` (the paper's equations written out), the mission and obstacle
terms straight from SPEC §1.3-§1.4. The verification suite judges every solver's `u` with it.
"""
from __future__ import annotations

import numpy as np

from . import trajectory
from .scenario import Obstacle, Scenario


def simulate(scenario: Scenario, u) -> np.ndarray:
    """States from controls by (2): x(k+1) = f(x(k), u(k)).

    Parameters
    ----------
    u : array_like, shape (K, m)

    Returns
    -------
    x : ndarray, shape (K+1, n), with ``x[0] = x(0)``.
    """
    u = np.asarray(u, dtype=float)
    K = scenario.horizon
    x = np.empty((K + 1, scenario.state_dim))
    x[0] = scenario.initial_state
    model, prm = scenario.model, scenario.model.params(scenario.vehicle)
    for k in range(K):
        x[k + 1] = model.step(x[k], u[k], scenario.dt, prm)
    return x


def obstacle_center(obstacle: Obstacle, k: int, dt: float) -> np.ndarray:
    """c_j(k) = c_j(0) + w_j k T, the constant-speed extrapolation (15)."""
    return np.asarray(obstacle.center) + np.asarray(obstacle.velocity) * k * dt


def gamma_at(obstacle: Obstacle, position: np.ndarray, center=None) -> float:
    """gamma of SPEC §1.3 (<= 0 means collision) with the obstacle's reference position at
    `center` (ignored for walls, which do not move)."""
    if obstacle.is_wall:
        return float((np.dot(obstacle.normal, position) - obstacle.offset) / obstacle.scale)
    r = position - center
    return float(np.sum((r / np.asarray(obstacle.radii)) ** 2) - 1.0)


def obstacle_gamma(obstacle: Obstacle, position: np.ndarray, k: int, dt: float) -> float:
    """gamma_j(k) of SPEC §1.3 at a position at time k T, the obstacle extrapolated by (15)."""
    center = None if obstacle.is_wall else obstacle_center(obstacle, k, dt)
    return gamma_at(obstacle, position, center)


def _gamma_path(obstacle: Obstacle, positions: np.ndarray, dt: float) -> np.ndarray:
    """gamma_j(k) for k = 1…K at once (`positions` shape (K, p)), as `obstacle_gamma` gives
    it one k at a time."""
    if obstacle.is_wall:
        return (positions @ np.asarray(obstacle.normal, dtype=float) - obstacle.offset) / obstacle.scale
    k = np.arange(1, len(positions) + 1)[:, None]
    centers = np.asarray(obstacle.center) + np.asarray(obstacle.velocity) * k * dt   # (15)
    return np.sum(((positions - centers) / np.asarray(obstacle.radii)) ** 2, axis=1) - 1.0


def gamma_table(scenario: Scenario, x: np.ndarray) -> np.ndarray:
    """gamma_j(k) for k = 0…K and every obstacle j, shape (K+1, N)."""
    p = scenario.p
    return np.array([[obstacle_gamma(o, x[k, :p], k, scenario.dt) for o in scenario.obstacles]
                     for k in range(scenario.horizon + 1)]).reshape(scenario.horizon + 1, len(scenario.obstacles))


def _vehicle_speed(scenario: Scenario, x: np.ndarray, u: np.ndarray, k: int) -> np.ndarray:
    """The planar velocity s(k) of the model (SPEC §1.1b): from (x(k), u(k)) at a control stage
    (single integrator: the control), from x(k) alone at a state stage (the speed state)."""
    model = scenario.model
    return model.speed(x[k], u[k] if model.speed_in_control else None, model.params(scenario.vehicle))


def _mission_speed_term(scenario: Scenario, position: np.ndarray, speed: np.ndarray) -> float:
    """The speed part of Mission 1 (10) or Mission 3 (14); 0 for Mission 2."""
    m = scenario.mission
    if m.type == "move_along_axis":
        a = m.axis_weights(scenario.p)
        desired = np.zeros(scenario.p)
        desired[0] = m.desired_speed
        return float(np.sum(a * (speed - desired) ** 2))  # (10)
    if m.type == "reach_point":
        to_target = np.asarray(m.target) - position
        v_desired = m.desired_speed * to_target / np.sqrt(to_target @ to_target + m.smoothing ** 2)  # (13)
        return float(m.weights[0] * np.sum((speed - v_desired) ** 2))  # (14)
    return 0.0


def _trajectory_term(scenario: Scenario, position: np.ndarray, k: int) -> float:
    """Mission 2 (12): a1 ||x(k) - x_d(k)||² + a2 d[x(k)]², along axis 1 or a polyline."""
    m = scenario.mission
    if m.waypoints is not None:   # the general x_d of SPEC §1.4 (`ocp.trajectory`)
        desired = trajectory.desired_position(m, scenario.p, k * scenario.dt)
        distance_sq = trajectory.distance_sq(m, position)
        return float(m.weights[0] * np.sum((position - desired) ** 2) + m.weights[1] * distance_sq)
    desired = np.zeros(scenario.p)
    desired[0] = m.trajectory_start + m.desired_speed * k * scenario.dt
    distance_sq = float(np.sum(position[1:] ** 2))  # d[x]²: squared distance to axis 1
    return float(m.weights[0] * np.sum((position - desired) ** 2) + m.weights[1] * distance_sq)


def _speed_limit_term(scenario: Scenario, speed: np.ndarray) -> float:
    """SPEC §1.1: c Σ_i (max(0, v_i − v_max,i)² + max(0, v_min,i − v_i)²), a smooth penalty."""
    lower, upper = scenario.vehicle.speed_limits()
    over = np.maximum(0.0, speed - upper) + np.maximum(0.0, lower - speed)   # one side at most is > 0
    return float(scenario.vehicle.speed_penalty * np.sum(over ** 2))


def cost_terms(scenario: Scenario, u) -> dict[str, float]:
    """J(u) split into its parts: ``mission``, ``control_effort``, ``speed_limits``,
    ``obstacles`` and ``total``."""
    u = np.asarray(u, dtype=float)
    K, p = scenario.horizon, scenario.p
    if u.shape != (K, scenario.control_dim):
        raise ValueError(f"u has shape {u.shape}; expected (K, m) = ({K}, {scenario.control_dim})")
    x = simulate(scenario, u)
    mission = effort = obstacles = limits = 0.0
    speed_terms_at = range(K) if scenario.model.speed_in_control else range(1, K + 1)
    for k in speed_terms_at:
        mission += _mission_speed_term(scenario, x[k, :p], _vehicle_speed(scenario, x, u, k))
    slots = list(scenario.model.speed_states(p))
    for k in range(1, K + 1):
        if scenario.vehicle.speed_limited:
            limits += _speed_limit_term(scenario, x[k, slots])
        if scenario.mission.type == "follow_trajectory":
            mission += _trajectory_term(scenario, x[k, :p], k)
    for o in scenario.obstacles:
        with np.errstate(over="ignore"):   # an overflowing penalty is J = inf, reported as such
            obstacles += float(np.sum(np.exp(-_gamma_path(o, x[1:, :p], scenario.dt))))  # psi = exp(-gamma)
    a_u = scenario.mission.control_weight
    if a_u:   # a_u Σ over the model's effort controls (SPEC §1.1b)
        effort = float(a_u * np.sum(u[:, list(scenario.model.effort_controls(p))] ** 2))
    return {"mission": mission, "control_effort": effort, "speed_limits": limits, "obstacles": obstacles,
            "total": mission + effort + limits + obstacles}


def evaluate_cost(scenario: Scenario, u) -> float:
    """J(u) exactly as SPEC §1.2 defines it (the value every report uses)."""
    return cost_terms(scenario, u)["total"]
