"""The scenarios the benchmark times, and the paper's 1994 Table I times.

- Table I: the reconstructed ``table1-easy-1…5`` and ``table1-complex-1…5`` (bundled).
- The paper's figures: ``fig1``, ``fig2a``, ``fig2b``, ``fig3`` (bundled).
- ``random``: seeded `ocp.random_scenarios.random_scenario`, Mission 1, single integrator, 2-D,
  three moving obstacles (K, T, bounds, weights and obstacles drawn from the seed).
- ``crossing`` (scaling sweeps): Mission 1, single integrator, 2-D, Table I's numbers
  (v_d = 2, box ±2.1, a = 0.02, T = 1), N discs each crossing axis 1 where and when the
  undeviated vehicle would be, at a time drawn uniformly in the middle 70 % of the horizon. A
  plain random family would put many obstacles nowhere near the path at large K, so the solve
  would not grow with the problem; here every obstacle is met.
"""
from __future__ import annotations

import numpy as np

from ocp import Mission, Obstacle, Scenario, Vehicle, load_bundled
from ocp.random_scenarios import random_scenario

TABLE1 = [f"table1-{kind}-{n}" for kind in ("easy", "complex") for n in range(1, 6)]
PAPER_FIGURES = ["fig1", "fig2a", "fig2b", "fig3"]
# Table I of the paper: computation times in seconds on a 20 MHz 80386 with 80387 coprocessor.
PAPER_1994_S = dict(zip(TABLE1, [0.04, 0.05, 0.05, 0.06, 0.07, 1.1, 1.22, 1.97, 2.71, 3.26]))


def family_of(name: str) -> str:
    """``table1-easy``, ``table1-complex``, ``paper`` or ``random``."""
    if name.startswith("table1-"):
        return name.rsplit("-", 1)[0]
    return "paper" if name in PAPER_FIGURES else "random"


def random_family(seeds) -> list[Scenario]:
    """Mission 1, single integrator, 2-D, three obstacles; the rest drawn from each seed."""
    return [random_scenario(seed, model="single_integrator", mission="move_along_axis", p=2,
                            n_obstacles=3, walls=False, name=f"random-{seed}") for seed in seeds]


def comparison_scenarios(random_seeds) -> list[Scenario]:
    """Table I, the paper's figures and the random family, in that order."""
    return [load_bundled(n) for n in TABLE1 + PAPER_FIGURES] + random_family(random_seeds)


def crossing_scenario(seed: int, K: int, N: int) -> Scenario:
    """K steps, N discs crossing the undeviated path (see the module docstring)."""
    rng = np.random.default_rng([seed, K, N])
    v_d, dt = 2.0, 1.0
    obstacles = []
    for _ in range(N):
        t_cross = dt * rng.uniform(0.15 * K, 0.85 * K)
        crossing = np.array([v_d * t_cross, rng.normal(0.0, 0.5)])
        speed = rng.uniform(0.5, 1.5) * rng.choice([-1.0, 1.0])
        velocity = np.array([rng.normal(0.0, 0.2), speed])
        center = crossing - velocity * t_cross        # c_j(0), so that c_j(t_cross) = crossing (15)
        radius = float(rng.uniform(1.0, 1.8))
        obstacles.append(Obstacle("disc", center=tuple(center), velocity=tuple(velocity),
                                  radii=(radius, radius)))
    vehicle = Vehicle("single_integrator", (0.0, 0.0), (-2.1, -2.1), (2.1, 2.1))
    mission = Mission("move_along_axis", v_d, (0.02, 0.02))
    return Scenario(f"crossing-K{K}-N{N}-s{seed}", K, dt, vehicle, mission, tuple(obstacles))
