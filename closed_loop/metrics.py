"""Closed-loop metrics of one run: clearance, collisions, accumulated cost, mission deviation,
time to target and per-step solve time against the sample time."""
from __future__ import annotations

import math

import numpy as np
from scipy.optimize import brentq

from ocp import Scenario, cost_terms
from ocp import trajectory
from ocp.evaluator import gamma_at

from .controller import ClosedLoopRun

REACH_TOLERANCE = 0.5     # Mission 3: "reached" once within this distance of the target


def ellipsoid_distance(r: np.ndarray, radii: np.ndarray) -> float:
    """Signed Euclidean distance from relative position r to an axis-aligned ellipsoid's surface
    (negative inside). The nearest surface point is y_i = rho_i² r_i / (rho_i² + t), with t the
    root of sum (rho_i r_i / (rho_i² + t))² = 1 that is largest (t > 0 outside, in (-min rho², 0)
    inside)."""
    r, rho2 = np.abs(np.asarray(r, float)), np.asarray(radii, float) ** 2
    if np.allclose(rho2, rho2[0]):
        return float(np.linalg.norm(r) - math.sqrt(rho2[0]))   # a disc or sphere
    level = float(np.sum(r ** 2 / rho2))
    if level == 1.0:
        return 0.0

    def surface(t):
        return float(np.sum(rho2 * r ** 2 / (rho2 + t) ** 2)) - 1.0

    if level > 1.0:
        hi = 1.0
        while surface(hi) > 0:
            hi *= 2.0
        t = brentq(surface, 0.0, hi, xtol=1e-14)
    else:
        smallest = np.isclose(rho2, rho2.min())
        if np.all(r[smallest] == 0):
            # Degenerate interior case (the point on the plane of the longer axes): t = -rho_min²;
            # if that candidate is inside the longer axes' section, the nearest point leaves the plane.
            y = np.where(smallest, 0.0, rho2 * r / np.where(smallest, 1.0, rho2 - rho2.min()))
            rest = float(np.sum((y / np.sqrt(rho2))[~smallest] ** 2))
            if rest <= 1.0:
                y[np.flatnonzero(smallest)[0]] = math.sqrt(rho2.min() * (1.0 - rest))
                return -float(np.linalg.norm(r - y))
        lo = -rho2.min()
        t = brentq(surface, lo * (1 - 1e-12), 0.0, xtol=1e-14)
    y = rho2 * r / (rho2 + t)
    distance = float(np.linalg.norm(r - y))
    return distance if level > 1.0 else -distance


def _distance(obstacle, position, center) -> float:
    if obstacle.is_wall:
        return float(np.dot(obstacle.normal, position) - obstacle.offset)
    return ellipsoid_distance(position - center, np.asarray(obstacle.radii))


def segment_min_gamma(obstacle, x0, x1, c0=None, c1=None) -> float:
    """The smallest gamma (SPEC §1.3) on straight-line motion from x0 to x1 while the obstacle's
    centre moves linearly from c0 to c1 (ignored for walls), exactly: for an ellipsoid gamma is a
    convex quadratic in the interval's fraction a, r(a) = r0 + a (r1 - r0); for a wall it is
    affine, smallest at an end."""
    if obstacle.is_wall:
        return min(gamma_at(obstacle, x0), gamma_at(obstacle, x1))
    inv = 1.0 / np.asarray(obstacle.radii, dtype=float)
    r0 = (np.asarray(x0, float) - c0) * inv
    d = (np.asarray(x1, float) - c1) * inv - r0
    dd = float(d @ d)
    a = min(max(-float(r0 @ d) / dd, 0.0), 1.0) if dd > 0.0 else 0.0
    r = r0 + a * d
    return float(r @ r) - 1.0


def _intervals(run: ClosedLoopRun):
    """(k, j, gamma at k-1, gamma at k, smallest gamma on the way) for every sample interval
    (k-1, k), k = 1…S, over which obstacle j is present."""
    p, world = run.scenario.p, run.world
    for j, o in enumerate(run.scenario.obstacles):
        for k in range(max(1, o.appear + 1), run.steps + 1):
            c0, c1 = (None, None) if o.is_wall else (world.positions[k - 1, j], world.positions[k, j])
            x0, x1 = run.x[k - 1, :p], run.x[k, :p]
            yield k, j, gamma_at(o, x0, c0), gamma_at(o, x1, c1), segment_min_gamma(o, x0, x1, c0, c1)


def clearance(run: ClosedLoopRun) -> list[dict]:
    """Per obstacle: min gamma and min signed distance over the sample times k = 1…S, and the
    smallest gamma on straight-line motion between samples (both vehicle and obstacle move
    linearly over each interval; `segment_min_gamma`)."""
    s, world, p = run.scenario, run.world, run.scenario.p
    between = {}
    for _k, j, _g0, _g1, g in _intervals(run):
        between[j] = min(between.get(j, math.inf), g)
    out = []
    for j, o in enumerate(s.obstacles):
        gammas, distances = [], []
        for k in range(1, run.steps + 1):
            if o.appear > k:
                continue
            c = None if o.is_wall else world.positions[k, j]
            pos = run.x[k, :p]
            gammas.append((gamma_at(o, pos, c), k))
            distances.append(_distance(o, pos, c))
        if not gammas:
            out.append({"obstacle": j, "shape": o.shape, "min_gamma": math.nan, "min_gamma_step": -1,
                        "min_distance": math.nan, "min_gamma_between_samples": math.nan})
            continue
        g, k_min = min(gammas)
        out.append({"obstacle": j, "shape": o.shape, "min_gamma": g, "min_gamma_step": k_min,
                    "min_distance": min(distances), "min_gamma_between_samples": min(between.get(j, math.inf), g)})
    return out


def crossings(run: ClosedLoopRun) -> list[dict]:
    """The sample intervals (k-1, k) whose straight-line motion passes through obstacle j while
    the vehicle is outside it at both samples: a collision that the samples (`collisions`) do
    not see, as when a step jumps over a thin obstacle (audit 15)."""
    return [{"from_k": k - 1, "to_k": k, "obstacle": j, "min_gamma": g}
            for k, j, g0, g1, g in _intervals(run) if g <= 0 and g0 > 0 and g1 > 0]


def collisions(run: ClosedLoopRun) -> list[tuple[int, int]]:
    """(k, j) for every sample time k = 0…S at which the vehicle is inside obstacle j (gamma <= 0)."""
    p = run.scenario.p
    hits = []
    for k in range(run.steps + 1):
        for j, g in enumerate(run.world.gamma(k, run.x[k, :p])):
            if not math.isnan(g) and g <= 0:
                hits.append((k, j))
    return hits


def _whole_run(run: ClosedLoopRun) -> Scenario:
    """The run as one OCP over S steps without obstacles: its evaluator gives the mission terms."""
    return run.scenario.replace(horizon=run.steps, obstacles=(), closed_loop=type(run.scenario.closed_loop)())


def accumulated_cost(run: ClosedLoopRun) -> dict[str, float]:
    """The mission cost of SPEC §1.2 summed along the closed-loop path, obstacle terms taken at
    the true obstacle positions: sum_{k<S} phi_u + sum_{k=1..S} phi_x."""
    terms = cost_terms(_whole_run(run), run.u)
    p, obstacles = run.scenario.p, 0.0
    for k in range(1, run.steps + 1):
        g = run.world.gamma(k, run.x[k, :p])
        obstacles += float(np.sum(np.exp(-g[~np.isnan(g)])))   # psi = exp(-gamma), Sec. V
    mission = terms["mission"] + terms["control_effort"] + terms["speed_limits"]
    return {"mission_cost": mission, "obstacle_cost": obstacles, "closed_loop_cost": mission + obstacles}


def _speeds(run: ClosedLoopRun) -> np.ndarray:
    """The planar velocities s of the run: at k = 0…S-1 from (x(k), u(k)) for a model whose s
    depends on the control, at k = 1…S from x(k) otherwise (SPEC §1.1b)."""
    model = run.scenario.model
    prm = model.params(run.scenario.vehicle)
    if model.speed_in_control:
        return np.array([model.speed(run.x[k], run.u[k], prm) for k in range(run.steps)])
    return np.array([model.speed(run.x[k], None, prm) for k in range(1, run.steps + 1)])


def deviation(run: ClosedLoopRun) -> dict[str, float]:
    """How far the motion is from the mission's desired motion."""
    s, p, m = run.scenario, run.scenario.p, run.scenario.mission
    out: dict[str, float] = {}
    speeds = _speeds(run)
    if m.type == "move_along_axis":
        desired = np.zeros(p)
        desired[0] = m.desired_speed
        dev = np.linalg.norm(speeds - desired, axis=1)
        out.update(speed_deviation_rms=float(np.sqrt(np.mean(dev ** 2))), speed_deviation_max=float(dev.max()))
    elif m.type == "follow_trajectory":
        # x_d and d[x] of SPEC §1.4: axis 1 or the polyline (then `axis_distance_*` is the
        # distance to the polyline)
        x_d = np.array([trajectory.desired_position(m, p, k * s.dt) for k in range(run.steps + 1)])
        dev = np.linalg.norm(run.x[:, :p] - x_d, axis=1)
        axis = np.sqrt([trajectory.distance_sq(m, x[:p]) for x in run.x])
        out.update(trajectory_deviation_rms=float(np.sqrt(np.mean(dev ** 2))),
                   trajectory_deviation_max=float(dev.max()), axis_distance_max=float(axis.max()),
                   axis_distance_final=float(axis[-1]))
    else:
        to_target = np.linalg.norm(run.x[:, :p] - np.asarray(m.target), axis=1)
        reached = np.flatnonzero(to_target <= REACH_TOLERANCE)
        out.update(target_distance_final=float(to_target[-1]),
                   time_to_target=float(reached[0] * s.dt) if reached.size else math.nan)
    speed = np.linalg.norm(speeds, axis=1)
    out["speed_min"] = float(speed.min())
    return out


def timing(run: ClosedLoopRun) -> dict[str, float]:
    """Per-step solve time against the re-planning period kappa T (the real-time criterion of
    Sec. IV: the solve must finish well within kappa T)."""
    t = np.array([plan.solve_time_s for plan in run.plans])
    period = run.replan_every * run.scenario.dt
    return {"solves": len(t), "solve_time_median_s": float(np.median(t)),
            "solve_time_p95_s": float(np.percentile(t, 95)), "solve_time_max_s": float(t.max()),
            "real_time_factor": float(t.max() / period),
            "budget_hits": sum(plan.status == "time_limit" for plan in run.plans),
            "over_budget": int(np.sum(t > run.budget_s)),
            "fallbacks": sum(plan.fallback for plan in run.plans),
            "statuses": {status: sum(p.status == status for p in run.plans)
                         for status in sorted({p.status for p in run.plans})}}


def metrics(run: ClosedLoopRun) -> dict:
    """Every metric of the run as one JSON-ready dict."""
    hits = collisions(run)
    clear = clearance(run)
    between = [c["min_gamma_between_samples"] for c in clear if not math.isnan(c["min_gamma_between_samples"])]
    return {
        "scenario": run.scenario.name, "solver": run.solver, "steps": run.steps,
        "replan_every": run.replan_every, "dt": run.scenario.dt,
        "budget_s": run.budget_s if math.isfinite(run.budget_s) else None,
        "collision": bool(hits), "collision_steps": sorted({k for k, _ in hits}),
        "collision_between_samples": bool(between) and min(between) <= 0,
        "crossings": crossings(run),
        "min_gamma": min((c["min_gamma"] for c in clear if not math.isnan(c["min_gamma"])), default=math.nan),
        "clearance": clear,
        **accumulated_cost(run), **deviation(run), **timing(run),
    }
