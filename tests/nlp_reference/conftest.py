"""Scenario factories for the nlp_reference tests."""
import dataclasses

import numpy as np
import pytest

from ocp import Mission, Obstacle, Scenario, Vehicle
from ocp.random_scenarios import MODEL_NAMES, random_scenario
from ocp.scenario import MISSIONS

SHAPES_BY_DIM = {2: ("ellipse", "disc", "wall"), 3: ("ellipsoid", "sphere", "wall")}


def every_shape(rng: np.random.Generator, scenario: Scenario) -> tuple[Obstacle, ...]:
    """One obstacle of each shape of the scenario's dimension, near the start, moving."""
    p = scenario.p
    x0 = np.asarray(scenario.vehicle.x0)
    out = []
    for shape in SHAPES_BY_DIM[p]:
        if shape == "wall":
            normal = rng.normal(size=p)
            normal /= np.linalg.norm(normal)
            out.append(Obstacle("wall", normal=tuple(normal), offset=float(normal @ x0 - rng.uniform(2, 5)),
                                scale=float(rng.uniform(0.5, 2.0))))
            continue
        radii = np.full(p, rng.uniform(0.8, 2.0)) if shape in ("disc", "sphere") else rng.uniform(0.8, 2.2, p)
        center = x0 + rng.uniform(-4.0, 6.0, p)
        out.append(Obstacle(shape, center=tuple(center), velocity=tuple(rng.normal(0, 0.6, p)),
                            radii=tuple(radii)))
    return tuple(out)


def sweep_scenario(seed: int, model: str, mission: str, p: int, horizon: int = 7) -> Scenario:
    """A random scenario of the given kind with an obstacle of every shape of dimension p."""
    base = random_scenario(seed, model=model, mission=mission, p=p, horizon=horizon, n_obstacles=0,
                           walls=False)
    return base.replace(obstacles=every_shape(np.random.default_rng(seed + 1000), base))


SWEEP = [(model, mission, p) for model in MODEL_NAMES for mission in MISSIONS for p in (2, 3)]


def convex_scenario(model: str, mission: str, p: int, desired_speed: float, horizon: int = 12) -> Scenario:
    """A convex QP scenario (no obstacles); desired_speed > 1.5 makes the upper bound active."""
    x0 = (0.3, 0.8, -1.3)[:p]
    kw = {"v0": (0.5, 0.3, -0.2)[:p]} if model == "double_integrator" else {}
    vehicle = Vehicle(model, x0=x0, u_min=(-1.0,) * p, u_max=(1.5,) * p, **kw)
    weights = (0.02, 0.05)
    control_weight = 0.01 if model == "double_integrator" else 0.0
    mission_ = Mission(mission, desired_speed=desired_speed, weights=weights, control_weight=control_weight)
    return Scenario(f"convex-{model}-{mission}-p{p}-vd{desired_speed}", horizon=horizon, dt=0.7,
                    vehicle=vehicle, mission=mission_)


@pytest.fixture
def fig1_family():
    """fig1 and variants of it that share its structure (other x0, T, weights, obstacle data)."""
    from ocp import load_bundled
    base = load_bundled("fig1")
    obstacles = list(base.obstacles)
    moved = dataclasses.replace(obstacles[2], center=(21.0, 1.0))
    return [
        base,
        base.replace(obstacles=tuple(obstacles[:2] + [moved] + obstacles[3:])),
        base.replace(vehicle=Vehicle("single_integrator", (0.5, -1.0), (-2.0, -2.2), (2.3, 2.0))),
        base.replace(dt=0.8, mission=Mission("move_along_axis", 1.7, (0.03, 0.01))),
    ]
