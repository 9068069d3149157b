"""Mission 2's desired trajectory x_d(k) and distance d[x] (SPEC §1.4, (12)), in plain NumPy.

Two forms (SPEC §1.4):

- the default axis-1 trajectory x_d(k) = [trajectory_start + v_d k T, 0, …], d[x] the distance
  to axis 1;
- the extension, a polyline given as waypoints (t_i, P_i), i = 0…n-1, times strictly increasing:
  x_d(t) is the point on it at time t, by linear interpolation between the waypoints of the
  bracketing times; before t_0 it is P_0 and after t_{n-1} it is P_{n-1} (the reference waits at
  its ends). d[x] is the Euclidean distance from x to the polyline through P_0 … P_{n-1}: the
  minimum over its segments of the point-segment distance (time plays no part in d).

Validates the waypoints for `Mission`; used by the independent evaluator (`ocp.evaluator`) and
the closed-loop metrics; the solvers code the same formulas on their own.
"""
from __future__ import annotations

import math

import numpy as np

from .errors import ScenarioError


def validated_waypoints(waypoints) -> tuple[tuple[float, ...], ...]:
    """`mission.waypoints` checked: at least 2 rows [t, x1, …, xp] of one length (>= 3), every
    number finite, times strictly increasing (the length p + 1 is checked by `Scenario`)."""
    rows = tuple(tuple(float(v) for v in row) for row in waypoints)
    if len(rows) < 2:
        raise ScenarioError("mission.waypoints", f"needs at least 2 points [t, x1, x2, …], got {len(rows)}")
    for i, row in enumerate(rows):
        key = f"mission.waypoints[{i}]"
        for j, v in enumerate(row):
            if not math.isfinite(v):
                raise ScenarioError(key, f"element {j} is {v}; every number must be finite")
        if len(row) != len(rows[0]) or len(row) < 3:
            raise ScenarioError(key, f"has {len(row)} numbers; every point is [t, x1, …, xp], "
                                     f"{len(rows[0])} numbers like the first")
        if i and row[0] <= rows[i - 1][0]:
            raise ScenarioError(key, f"time {row[0]} is not after the previous {rows[i - 1][0]}; "
                                     "times must strictly increase")
    return rows


def desired_position(mission, p: int, t: float) -> np.ndarray:
    """x_d at time t (seconds from the scenario's k = 0), shape (p,)."""
    if mission.waypoints is None:
        desired = np.zeros(p)
        desired[0] = mission.trajectory_start + mission.desired_speed * t
        return desired
    times, points = mission.polyline()
    return np.array([np.interp(t, times, points[:, i]) for i in range(p)])   # np.interp holds the ends


def segment_nearest(points: np.ndarray, x: np.ndarray) -> np.ndarray:
    """The point of the polyline through `points` (n, p) nearest to x (p,) (the first segment's
    point on a tie)."""
    best, best_d2 = points[0], np.inf
    for a, b in zip(points[:-1], points[1:]):
        e = b - a
        length2 = float(e @ e)
        tau = 0.0 if length2 == 0.0 else min(max(float((x - a) @ e) / length2, 0.0), 1.0)
        q = a + tau * e
        d2 = float((x - q) @ (x - q))
        if d2 < best_d2:
            best, best_d2 = q, d2
    return best


def distance_sq(mission, x: np.ndarray) -> float:
    """d[x]²: squared distance from the position x (p,) to axis 1 or to the polyline."""
    if mission.waypoints is None:
        return float(np.sum(x[1:] ** 2))
    q = segment_nearest(mission.polyline()[1], x)
    return float((x - q) @ (x - q))
