"""The true world of a closed-loop run: obstacles that move "in a nonpredictable way" (Sec. V).

The world knows each obstacle's true motion: the scripted speed changes of the scenario file
(`motion`), optional seeded random changes of speed and heading, and the step at which it appears.
The controller never reads this; it gets only `measure(k)`: the obstacles present at time k with
their positions, current speeds and sizes, exactly what Sec. IV lists as the measurements.
"""
from __future__ import annotations

import math
from dataclasses import dataclass, replace

import numpy as np

from ocp import Obstacle, Scenario
from ocp.evaluator import gamma_at


@dataclass(frozen=True)
class RandomMotion:
    """Seeded random changes of the obstacles' speed and heading, on top of the scripted ones.

    At every step each moving obstacle changes, with probability `probability`, its speed by a
    factor exp(N(0, speed_sigma)) and its heading (2-D: a rotation; 3-D: a rotation about a random
    axis) by N(0, heading_sigma) radians.
    """

    seed: int
    probability: float = 0.2
    speed_sigma: float = 0.2
    heading_sigma: float = 0.4

    def __post_init__(self):
        if not 0 <= self.probability <= 1:
            raise ValueError(f"probability = {self.probability!r}; must be in [0, 1]")
        for name in ("speed_sigma", "heading_sigma"):
            if not getattr(self, name) >= 0:
                raise ValueError(f"{name} = {getattr(self, name)!r}; must be >= 0")


def _rotated(velocity: np.ndarray, angle: float, rng: np.random.Generator) -> np.ndarray:
    if velocity.size == 2:
        c, s = math.cos(angle), math.sin(angle)
        return np.array([c * velocity[0] - s * velocity[1], s * velocity[0] + c * velocity[1]])
    axis = rng.normal(size=3)
    axis /= np.linalg.norm(axis)
    # Rodrigues' rotation formula
    return (velocity * math.cos(angle) + np.cross(axis, velocity) * math.sin(angle)
            + axis * (axis @ velocity) * (1 - math.cos(angle)))


class World:
    """True obstacle trajectories over `steps` sample steps, fixed at construction.

    Every trajectory is computed once, up front, from the scenario and the seed, so the world is
    the same whatever the controller does (and a test can change one part of it and compare).

    Parameters
    ----------
    scenario : Scenario
        Its obstacles at time 0 (or at their `appear` step) with `velocity` and `motion`.
    steps : int
        Sample steps S: positions are known for k = 0…S.
    random_motion : RandomMotion or None
    """

    def __init__(self, scenario: Scenario, steps: int, random_motion: RandomMotion | None = None):
        if steps < 1:
            raise ValueError(f"steps = {steps!r}; must be >= 1")
        self.scenario = scenario
        self.steps = int(steps)
        self.obstacles = scenario.obstacles
        p, dt = scenario.p, scenario.dt
        rng = np.random.default_rng(random_motion.seed) if random_motion else None
        n = len(self.obstacles)
        # positions[k, j] and velocities[k, j]: true c_j(k) and the speed w_j(k) it moves with over
        # [kT, (k+1)T]; NaN while obstacle j has not appeared. Walls: zero speed, no position.
        self.positions = np.full((self.steps + 1, n, p), np.nan)
        self.velocities = np.full((self.steps + 1, n, p), np.nan)
        for j, o in enumerate(self.obstacles):
            if o.is_wall:
                self.velocities[o.appear:, j] = 0.0
                continue
            changes = {m.step: np.asarray(m.velocity) for m in o.motion}
            position, velocity = np.asarray(o.center, float), np.asarray(o.velocity, float)
            for k in range(o.appear, self.steps + 1):
                if k in changes:
                    velocity = changes[k]
                if rng is not None and rng.random() < random_motion.probability and np.any(velocity):
                    velocity = _rotated(velocity, rng.normal(0, random_motion.heading_sigma), rng)
                    velocity = velocity * math.exp(rng.normal(0, random_motion.speed_sigma))
                self.positions[k, j] = position
                self.velocities[k, j] = velocity
                position = position + velocity * dt

    def present(self, k: int) -> list[int]:
        """Indices of the obstacles present (appeared) at time k."""
        return [j for j, o in enumerate(self.obstacles) if o.appear <= k]

    def measure(self, k: int) -> tuple[Obstacle, ...]:
        """What the controller sees at time k: each present obstacle's position, speed and size.

        Scripted `motion` and `appear` are stripped: the controller extrapolates at constant speed
        (15) and knows nothing of the future.
        """
        if not 0 <= k <= self.steps:
            raise ValueError(f"k = {k}; the world is known for 0…{self.steps}")
        seen = []
        for j in self.present(k):
            o = self.obstacles[j]
            if o.is_wall:
                seen.append(replace(o, motion=(), appear=0))
            else:
                seen.append(replace(o, center=tuple(self.positions[k, j]),
                                    velocity=tuple(self.velocities[k, j]), motion=(), appear=0))
        return tuple(seen)

    def gamma(self, k: int, position) -> np.ndarray:
        """True gamma_j at time k for every obstacle (NaN where not present), shape (N,)."""
        position = np.asarray(position, float)
        out = np.full(len(self.obstacles), np.nan)
        for j in self.present(k):
            out[j] = gamma_at(self.obstacles[j], position, self.positions[k, j])
        return out
