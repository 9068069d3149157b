"""Scenario families and suites (issue 4): seeded, reproducible generators of `Scenario`s.

A family is a name and a generator ``(size, seed) -> list[Scenario]``; a suite is a named set of
(family, size). The same suite and seed always give the same scenarios.
"""
from __future__ import annotations

from dataclasses import replace
from typing import Callable

import numpy as np

from ocp import ClosedLoop, Mission, MotionChange, Obstacle, Scenario, Vehicle, bundled_scenarios, load_bundled
from ocp.random_scenarios import NONLINEAR_MODEL_NAMES, random_scenario, with_polyline

PAPER_ORDER = ["fig1", "fig2a", "fig2b", "fig3"] + [f"table1-{s}-{n}" for s in ("easy", "complex") for n in range(1, 6)]


def _paper(size: int, seed: int) -> list[Scenario]:
    names = [n for n in PAPER_ORDER if n in bundled_scenarios()]
    return [load_bundled(n) for n in names[:size]]


def _convex(size: int, seed: int) -> list[Scenario]:
    """No obstacles, Missions 1-2, both models, p = 2, 3; every other one with v_d above the
    bound so the optimum has active bounds."""
    out = []
    models = ("single_integrator", "double_integrator")
    missions = ("move_along_axis", "follow_trajectory")
    for i in range(size):
        s = random_scenario(seed * 100_003 + i, model=models[i % 2], mission=missions[(i // 2) % 2],
                            p=2 + (i // 4) % 2, n_obstacles=0, walls=False, horizon=15,
                            name=f"convex-{i:03d}")
        if i % 8 >= 4 and s.model.speed_in_control:   # active speed bounds
            bound = 0.8 * s.mission.desired_speed
            s = replace(s, vehicle=replace(s.vehicle, u_min=(-bound,) * s.p, u_max=(bound,) * s.p))
        out.append(s)
    return out


def _random_mission(mission: str, tag: str) -> Callable[[int, int], list[Scenario]]:
    def family(size: int, seed: int) -> list[Scenario]:
        return [random_scenario(seed * 100_003 + 17 * i + len(tag), model="single_integrator", mission=mission,
                                p=2, n_obstacles=1 + i % 5, walls=i % 3 == 2, horizon=20,
                                name=f"{tag}-{i:03d}") for i in range(size)]
    return family


def _double_integrator(size: int, seed: int) -> list[Scenario]:
    missions = ("move_along_axis", "reach_point", "follow_trajectory")
    return [random_scenario(seed * 100_003 + 31 * i + 5, model="double_integrator", mission=missions[i % 3],
                            p=2, n_obstacles=i % 4, walls=False, horizon=15, name=f"di-{i:03d}")
            for i in range(size)]


def _three_d(size: int, seed: int) -> list[Scenario]:
    models = ("single_integrator", "double_integrator")
    missions = ("move_along_axis", "reach_point", "follow_trajectory")
    return [random_scenario(seed * 100_003 + 37 * i + 7, model=models[i % 2], mission=missions[i % 3], p=3,
                            n_obstacles=1 + i % 3, walls=i % 4 == 3, horizon=15, name=f"3d-{i:03d}")
            for i in range(size)]


def _stress(size: int, seed: int) -> list[Scenario]:
    """Many obstacles and long horizons: N up to 20, K up to 100."""
    rng = np.random.default_rng(seed + 99)
    out = []
    for i in range(size):
        K = int([40, 60, 80, 100][i % 4])
        N = int(rng.integers(8, 21))
        out.append(random_scenario(seed * 100_003 + 41 * i + 11, model="single_integrator",
                                   mission=("move_along_axis", "reach_point")[i % 2], p=2, n_obstacles=N,
                                   walls=False, horizon=K, name=f"stress-{i:03d}"))
    return out


def _nonlinear(size: int, seed: int) -> list[Scenario]:
    """The nonlinear models of SPEC §1.1b (issue 13): random Missions 1-3 with 1-5 obstacles,
    unicycle, unicycle_acc and bicycle in turn, the initial heading alternating in sign; every
    other block of Mission 2 scenarios (one per model) follows a bent polyline of 3-5 waypoints
    (SPEC §1.4 extension, ``nl-MODEL-poly-NNN``) instead of axis 1."""
    missions = ("move_along_axis", "follow_trajectory", "reach_point")
    out = []
    for i in range(size):
        model = NONLINEAR_MODEL_NAMES[i % 3]
        s = random_scenario(seed * 100_003 + 43 * i + 19, model=model, mission=missions[(i // 3) % 3],
                            n_obstacles=1 + i % 5, walls=i % 4 == 3, horizon=12, name=f"nl-{model}-{i:03d}")
        sign = 1.0 if i % 2 == 0 else -1.0
        s = s.replace(vehicle=replace(s.vehicle, heading0=sign * abs(s.vehicle.heading0)))
        if s.mission.type == "follow_trajectory" and (i // 9) % 2 == 1:
            s = with_polyline(s, seed * 100_003 + i, n_points=3 + (i // 18) % 3)
            s = s.replace(name=f"nl-{model}-poly-{i:03d}")
        out.append(s)
    return out


def _hard(size: int, seed: int) -> list[Scenario]:
    """Hard numerical cases (issue 8): both solvers must return honest statuses, never crash."""
    box = Vehicle("single_integrator", (0.0, 0.0), (-2.1, -2.1), (2.1, 2.1))
    m1 = Mission("move_along_axis", 2.0, (0.02, 0.02))
    m3 = Mission("reach_point", 2.0, (0.02,), target=(16.0, 0.0))
    disc = lambda c, r, v=(0.0, 0.0): Obstacle("disc", center=c, velocity=v, radii=(r, r))  # noqa: E731
    wall_below = lambda offset, scale: Obstacle("wall", normal=(0.0, 1.0), offset=offset, scale=scale)  # noqa: E731
    cases = [
        Scenario("hard-start-inside", 20, 1.0, box, m1, (disc((0.3, 0.1), 2.0),)),
        Scenario("hard-overlapping", 20, 1.0, box, m3, (disc((4.0, 0.5), 2.0), disc((5.5, -0.5), 2.0),
                                                        disc((5.0, 0.0), 1.0, (-0.2, 0.0)))),
        Scenario("hard-far-away", 20, 1.0, box, m1, (disc((1e4, 1e4), 1.0), disc((-3e3, 5e3), 0.5))),
        Scenario("hard-wall-violated", 20, 1.0, box, m1, (wall_below(30.0, 0.1),)),        # gamma = -300
        Scenario("hard-wall-overflow", 20, 1.0, box, m1, (wall_below(1e3, 0.5),)),         # exp(2000) = inf
        Scenario("hard-tiny-dt", 25, 0.01, Vehicle("single_integrator", (0.0, 0.0), (-3.0, -3.0), (3.0, 3.0)),
                 m1, (disc((0.3, 0.02), 0.05, (-0.5, 0.0)),)),
        Scenario("hard-huge-radii", 20, 1.0, box, m1, (disc((20.0, 1003.0), 1e3),
                                                       Obstacle("ellipse", center=(25.0, -2000.0), velocity=(0.0, 0.0),
                                                                radii=(1e3, 1.99e3)))),
        Scenario("hard-K1", 1, 1.0, box, m3, (disc((1.5, 0.3), 1.0),)),
        Scenario("hard-K1-free", 1, 1.0, box, m1),
        Scenario("hard-all-at-bounds", 15, 1.0, Vehicle("single_integrator", (0.0, 0.0), (-1.0, -1.0), (1.0, 1.0)),
                 Mission("move_along_axis", 5.0, (0.02, 0.02)), (disc((30.0, 10.0), 1.0),)),
        Scenario("hard-di-inside", 15, 1.0, Vehicle("double_integrator", (0.0, 0.0), (-1.0, -1.0), (1.0, 1.0), v0=(1.0, 0.0)),
                 m3, (disc((0.5, 0.0), 1.5),)),
    ]
    return cases[:size]


def _closed_loop_paper(size: int, seed: int) -> list[Scenario]:
    """Figs. 1-3 in closed loop, with the obstacles' scripted unpredictable motion."""
    return [s.replace(name=f"cl-{s.name}") for s in _paper(min(size, 4), seed)]


def _turned(velocity: np.ndarray, angle: float, factor: float) -> tuple[float, ...]:
    c, s = np.cos(angle), np.sin(angle)
    return tuple(factor * np.array([c * velocity[0] - s * velocity[1], s * velocity[0] + c * velocity[1]]))


def _closed_loop_random(size: int, seed: int, model: str = "single_integrator", tag: str = "cl-random",
                        horizon: int = 20) -> list[Scenario]:
    """Random Missions 1-3 in closed loop: every moving obstacle changes speed and heading up to
    twice, unpredictably (at most 30°, x0.7-1.3); every fourth scenario has an obstacle that
    appears only at step 3-6. All of it is written into the scenario as `motion`/`appear`."""
    missions = ("move_along_axis", "follow_trajectory", "reach_point")
    out = []
    for i in range(size):
        rng = np.random.default_rng([seed, i, 53])
        s = random_scenario(seed * 100_003 + 59 * i + 13, model=model, mission=missions[i % 3],
                            p=2, n_obstacles=1 + i % 4, walls=i % 3 == 2, horizon=horizon, name=f"{tag}-{i:03d}")
        moving = [j for j, o in enumerate(s.obstacles) if not o.is_wall]
        obstacles = list(s.obstacles)
        for j in moving:
            velocity = np.asarray(obstacles[j].velocity)
            steps = sorted(int(k) for k in rng.choice(np.arange(2, 16), size=int(rng.integers(0, 3)), replace=False))
            changes = []
            for k in steps:
                velocity = np.asarray(_turned(velocity, rng.uniform(-np.pi / 6, np.pi / 6), rng.uniform(0.7, 1.3)))
                changes.append(MotionChange(k, tuple(velocity)))
            appear = int(rng.integers(3, 7)) if i % 4 == 3 and j == moving[-1] else 0
            obstacles[j] = replace(obstacles[j], motion=tuple(changes), appear=appear)
        out.append(s.replace(obstacles=tuple(obstacles), closed_loop=ClosedLoop(steps=20)))
    return out


def _closed_loop_unicycle(size: int, seed: int) -> list[Scenario]:
    """`closed_loop_random` with a unicycle (SPEC §1.1b), K = 12."""
    return _closed_loop_random(size, seed + 7, model="unicycle", tag="cl-unicycle", horizon=12)


FAMILIES: dict[str, Callable[[int, int], list[Scenario]]] = {
    "paper": _paper,
    "convex": _convex,
    "random_m1": _random_mission("move_along_axis", "m1"),
    "random_m2": _random_mission("follow_trajectory", "m2"),
    "random_m3": _random_mission("reach_point", "m3"),
    "double_integrator": _double_integrator,
    "3d": _three_d,
    "stress": _stress,
    "hard": _hard,
    "closed_loop_paper": _closed_loop_paper,
    "closed_loop_random": _closed_loop_random,
    "nonlinear": _nonlinear,
    "closed_loop_unicycle": _closed_loop_unicycle,
}
CLOSED_LOOP_FAMILIES = ("closed_loop_paper", "closed_loop_random", "closed_loop_unicycle")
CLOSED_LOOP_FAULTS = "closed_loop_faults"   # the fault catalogue's closed-loop tasks (verification.catalogue)
CLOSED_LOOP_TASKS = CLOSED_LOOP_FAMILIES + (CLOSED_LOOP_FAULTS,)   # tasks run as rolling horizon controllers

SUITES: dict[str, dict[str, int]] = {
    # the CI gate: every family, >= 150 scenarios, within 60 s on 2 cores
    "default": {"paper": 14, "convex": 24, "random_m1": 24, "random_m2": 24, "random_m3": 24,
                "double_integrator": 20, "3d": 20, "stress": 4, "closed_loop_paper": 4,
                "closed_loop_random": 12, "nonlinear": 36, "closed_loop_unicycle": 2},
    "paper": {"paper": 14},
    "hard": {"hard": 11},
    "closed_loop": {"closed_loop_paper": 4, "closed_loop_random": 12, "closed_loop_unicycle": 3},
    "nonlinear": {"nonlinear": 36},
    # the sweep (issue 7): >= 5,000 scenarios, every family; the closed-loop ones are the slowest
    "full": {"paper": 14, "convex": 640, "random_m1": 1000, "random_m2": 1000, "random_m3": 1000,
             "double_integrator": 600, "3d": 600, "stress": 60, "hard": 11, "closed_loop_paper": 4,
             "closed_loop_random": 100, "nonlinear": 600, "closed_loop_unicycle": 30},
}


def suite_scenarios(suite: str, seed: int = 0, families: list[str] | None = None) -> list[tuple[str, Scenario]]:
    """(family, scenario) pairs of a suite, optionally restricted to some families.

    Raises
    ------
    KeyError
        For an unknown suite or family, listing the known ones.
    """
    if suite not in SUITES:
        raise KeyError(f"unknown suite {suite!r}; known: {sorted(SUITES)}")
    sizes = SUITES[suite]
    if families:
        unknown = [f for f in families if f not in FAMILIES]
        if unknown:
            raise KeyError(f"unknown families {unknown}; known: {sorted(FAMILIES)}")
        # a family outside this suite runs at its default size (the full suite's where it is not in default)
        sizes = {f: sizes[f] if f in sizes else SUITES["default"].get(f, SUITES["full"][f]) for f in families}
    return [(family, s) for family, size in sizes.items() for s in FAMILIES[family](size, seed)]
