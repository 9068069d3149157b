"""Seeded random scenarios of every model, mission, dimension and obstacle shape.

Used by the tests (gradient and agreement sweeps) and by the verification suite's random
families. The same seed always gives the same scenario.
"""
from __future__ import annotations

from dataclasses import replace

import numpy as np

from .scenario import MISSIONS, Mission, Obstacle, Scenario, Vehicle

MODEL_NAMES = ("single_integrator", "double_integrator")    # drawn when no model is given
NONLINEAR_MODEL_NAMES = ("unicycle", "unicycle_acc", "bicycle")


def _obstacle_along_path(rng: np.random.Generator, p: int, start: np.ndarray, heading: np.ndarray,
                         speed: float, K: int, dt: float, shape: str | None) -> Obstacle:
    """An ellipse/disc (p = 2) or ellipsoid/sphere (p = 3) near the nominal path, moving."""
    if shape is None:
        shape = rng.choice(["ellipse", "disc"] if p == 2 else ["ellipsoid", "sphere"])
    s = rng.uniform(0.2, 0.9) * speed * K * dt
    offset = rng.normal(0.0, 2.0, p)
    offset -= heading * (offset @ heading)  # sideways from the path
    center = start + heading * s + offset
    velocity = rng.normal(0.0, 0.6, p)
    if shape in ("disc", "sphere"):
        radii = np.full(p, rng.uniform(0.8, 2.0))
    else:
        radii = rng.uniform(0.8, 2.2, p)
    return Obstacle(shape, center=tuple(center), velocity=tuple(velocity), radii=tuple(radii))


def _wall(rng: np.random.Generator, p: int, start: np.ndarray) -> Obstacle:
    """An immobile wall parallel to axis 1, a few units beside the start."""
    side = rng.choice([-1.0, 1.0])
    normal = np.zeros(p)
    normal[1] = -side
    distance = rng.uniform(4.0, 7.0)
    return Obstacle("wall", normal=tuple(normal), offset=float(-side * start[1] - distance),
                    scale=float(rng.uniform(0.5, 1.5)))


def random_scenario(seed: int, *, model: str | None = None, mission: str | None = None,
                    p: int | None = None, n_obstacles: int | None = None, horizon: int | None = None,
                    walls: bool | None = None, name: str | None = None) -> Scenario:
    """A random but well-posed OCP; every argument left None is drawn from the seed.

    Parameters
    ----------
    seed : int
    model : str, optional
        ``single_integrator`` or ``double_integrator`` (drawn when None), or one of the
        nonlinear models of SPEC §1.1b (``unicycle``, ``unicycle_acc``, ``bicycle``; p = 2, a
        random heading θ(0) of either sign).
    mission : str, optional
        One of `ocp.scenario.MISSIONS`.
    p : int, optional
        Space dimension, 2 or 3.
    n_obstacles : int, optional
        Moving obstacles (walls come on top when `walls`).
    horizon : int, optional
        K (default drawn from 5…25).
    walls : bool, optional
        Add one wall beside the path.
    """
    if model in NONLINEAR_MODEL_NAMES:
        return _random_nonlinear(seed, model, mission, n_obstacles, horizon, walls, name)
    rng = np.random.default_rng(seed)
    model = model or str(rng.choice(MODEL_NAMES))
    mission = mission or str(rng.choice(MISSIONS))
    p = p or int(rng.choice([2, 3]))
    K = horizon or int(rng.integers(5, 26))
    dt = float(rng.choice([0.5, 1.0, 1.0, 1.5]))
    n_obstacles = int(rng.integers(0, 4)) if n_obstacles is None else n_obstacles
    walls = bool(rng.random() < 0.3) if walls is None else walls
    x0 = rng.normal(0.0, 1.0, p)
    x0[1] = rng.uniform(-1.0, 1.0)
    v_d = float(rng.uniform(1.0, 2.5))
    if model == "single_integrator":
        bound = float(rng.uniform(1.2, 1.1 * v_d + 0.6))
        vehicle = Vehicle(model, tuple(x0), tuple([-bound] * p), tuple([bound] * p))
    else:
        bound = float(rng.uniform(0.4, 1.5))
        v0 = rng.normal(0.0, 0.5, p)
        vehicle = Vehicle(model, tuple(x0), tuple([-bound] * p), tuple([bound] * p), v0=tuple(v0))
    heading = np.zeros(p)
    heading[0] = 1.0
    control_weight = float(rng.uniform(0.0, 0.05)) if model == "double_integrator" else 0.0
    if mission == "reach_point":
        direction = rng.normal(0.0, 0.3, p)
        direction[0] = 1.0
        heading = direction / np.linalg.norm(direction)
        target = x0 + heading * v_d * K * dt * rng.uniform(0.5, 1.1)
        m = Mission(mission, v_d, (float(rng.uniform(0.01, 0.1)),), target=tuple(target),
                    control_weight=control_weight)
    else:
        weights = tuple(float(w) for w in rng.uniform(0.01, 0.1, 2))
        m = Mission(mission, v_d, weights, control_weight=control_weight)
    obstacles = [_obstacle_along_path(rng, p, x0, heading, v_d, K, dt, None) for _ in range(n_obstacles)]
    if walls:
        obstacles.append(_wall(rng, p, x0))
    if model == "double_integrator" and rng.random() < 0.5:   # drawn last: earlier draws unchanged
        limit = float(v_d * rng.uniform(0.8, 1.2))            # SPEC §1.1 speed limits, as a penalty
        vehicle = replace(vehicle, v_min=(-limit,) * p, v_max=(limit,) * p,
                          speed_penalty=float(rng.uniform(1.0, 20.0)))
    return Scenario(name or f"random-{seed}", K, dt, vehicle, m, tuple(obstacles))


def _random_nonlinear(seed: int, model: str, mission: str | None, n_obstacles: int | None,
                      horizon: int | None, walls: bool | None, name: str | None) -> Scenario:
    """A random 2-D OCP of a nonlinear model (SPEC §1.1b): heading θ(0) of either sign up to
    ±π/4, forward speeds only, a turn-rate (or steering) box, obstacles near the nominal path."""
    rng = np.random.default_rng([seed, 1301])
    p = 2
    mission = mission or str(rng.choice(MISSIONS))
    K = horizon or int(rng.integers(8, 21))
    dt = float(rng.choice([0.5, 1.0]))
    n_obstacles = int(rng.integers(0, 4)) if n_obstacles is None else n_obstacles
    walls = bool(rng.random() < 0.3) if walls is None else walls
    x0 = np.array([rng.normal(0.0, 1.0), rng.uniform(-1.0, 1.0)])
    heading0 = float(rng.choice([-1.0, 1.0]) * rng.uniform(0.05, np.pi / 4))
    v_d = float(rng.uniform(1.0, 2.0))
    v_max = float(v_d * rng.uniform(1.05, 1.5))
    omega = float(rng.uniform(0.4, 1.0))
    control_weight = float(rng.uniform(0.0, 0.05))
    if model == "unicycle":
        vehicle = Vehicle(model, tuple(x0), (0.0, -omega), (v_max, omega), heading0=heading0)
    elif model == "unicycle_acc":
        a = float(rng.uniform(0.5, 1.5))
        vehicle = Vehicle(model, tuple(x0), (-a, -omega), (a, omega), heading0=heading0,
                          speed0=float(rng.uniform(0.0, v_d)))
        if rng.random() < 0.5:
            vehicle = replace(vehicle, v_min=(0.0,), v_max=(v_max,), speed_penalty=float(rng.uniform(1.0, 20.0)))
    else:
        delta = float(rng.uniform(0.3, 0.7))
        vehicle = Vehicle(model, tuple(x0), (0.0, -delta), (v_max, delta), heading0=heading0,
                          wheelbase=float(rng.uniform(1.0, 3.0)))
    heading = np.array([1.0, 0.0])
    if mission == "reach_point":
        direction = np.array([1.0, rng.normal(0.0, 0.3)])
        heading = direction / np.linalg.norm(direction)
        target = x0 + heading * v_d * K * dt * rng.uniform(0.5, 1.0)
        m = Mission(mission, v_d, (float(rng.uniform(0.01, 0.1)),), target=tuple(target),
                    control_weight=control_weight)
    else:
        weights = tuple(float(w) for w in rng.uniform(0.01, 0.1, 2))
        m = Mission(mission, v_d, weights, control_weight=control_weight)
    obstacles = [_obstacle_along_path(rng, p, x0, heading, v_d, K, dt, None) for _ in range(n_obstacles)]
    if walls:
        obstacles.append(_wall(rng, p, x0))
    return Scenario(name or f"random-{model}-{seed}", K, dt, vehicle, m, tuple(obstacles))


def with_polyline(scenario: Scenario, seed: int, n_points: int = 3) -> Scenario:
    """`scenario` (a Mission 2) following a bent polyline instead of axis 1 (SPEC §1.4 extension):
    `n_points` waypoints from x_d(0) = (x_1(0), 0, …) at t = 0, at the mission's speed v_d, each
    segment turned by 15-45° (alternating side) from the previous one, the last at t = K T; the
    weights stay. The polyline's times span the horizon, so x_d moves all along it."""
    m = scenario.mission
    if m.type != "follow_trajectory" or m.waypoints is not None:
        raise ValueError(f"with_polyline: {scenario.name!r} is not an axis-1 follow_trajectory")
    rng = np.random.default_rng([seed, 1409])
    p, span = scenario.p, scenario.horizon * scenario.dt
    times = np.linspace(0.0, span, n_points)
    point = np.zeros(p)
    point[0] = m.trajectory_start
    rows, angle, side = [(0.0, *point)], 0.0, float(rng.choice([-1.0, 1.0]))
    for i in range(1, n_points):
        angle += side * float(rng.uniform(np.pi / 12, np.pi / 4)) if i > 1 else 0.0
        side = -side
        direction = np.zeros(p)
        direction[:2] = np.cos(angle), np.sin(angle)
        point = point + m.desired_speed * (times[i] - times[i - 1]) * direction
        rows.append((float(times[i]), *map(float, point)))
    mission = Mission("follow_trajectory", None, m.weights, control_weight=m.control_weight, waypoints=tuple(rows))
    return scenario.replace(mission=mission)
