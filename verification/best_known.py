"""The best-known optimum of a scenario and every solver's optimality gap (SPEC §4.1).

A local minimum is not enough for an audit to pass: the answer must be as good as the best one
known. The best-known optimum J_best is the lowest *verified* cost among

- the reference from the desired-motion start (its ordinary solve, Sec. III-B);
- the reference from one start per homotopy class: every obstacle that the desired path meets
  (comes within gamma <= `MEET_GAMMA` of, i.e. within sqrt(2) of its radii) can be passed on
  either side; the start bends the desired path around each met obstacle to the chosen side at
  the time of closest approach. All 2^M classes when 2^M <= `GapPolicy.max_starts`, else a
  sample of that many, seeded by the scenario;
- Clarabel's certified global optimum where the OCP is convex;
- the audited solver's own answer, when it is verified (then its gap is 0).

"Verified" means the reference's KKT check (`kkt_ipopt`) and second order on the critical cone
pass (the audited answer: `kkt_paper` and second order). The reference-side result is a plain
dict (`entry`) so that a sweep computes it once per scenario and keeps it in its store
(`BestKnownCache`).

Each solver's gap is ``(J - J_best) / max(1, |J_best|)`` (check ``optimality_gap``); the gate
judges the audited solver's gaps by `tolerances.GapPolicy` (`verification.policy`).
"""
from __future__ import annotations

import itertools
import json
import math
from pathlib import Path

import numpy as np

from nlp_reference.cache import StructureCache
from ocp import Scenario, ScenarioError, SolveResult, evaluate_cost
from ocp.safe_read import read_json

from . import checks
from .checks import INFORMATIONAL, CheckOutcome
from .tolerances import Config

MEET_GAMMA = 1.0      # the desired path "meets" an obstacle when gamma <= this somewhere on it
DETOUR_MARGIN = 1.5   # the bent path passes at this many times the obstacle's extent
FORMAT = "ocp-verify-best-known/1"
MAX_CACHE_BYTES = 256 << 20   # about 190 bytes per scenario and context: 1.1 MB for suite full


def _desired_path(scenario: Scenario) -> np.ndarray:
    """Positions x(0…K) of the desired motion (the reference's cold start), shape (K+1, p)."""
    from nlp_reference.guess import desired_motion
    from nlp_reference.parameters import parameter_values
    _, x = desired_motion(scenario, parameter_values(scenario))
    return x[:, :scenario.p]


def met_obstacles(scenario: Scenario, path: np.ndarray) -> list[tuple[int, int]]:
    """(obstacle index, step of closest approach) for every obstacle the path meets; walls have
    one side only and are never "met"."""
    K, dt = scenario.horizon, scenario.dt
    steps = np.arange(K + 1)
    met = []
    for j, o in enumerate(scenario.obstacles):
        if o.is_wall:
            continue
        centres = np.asarray(o.center) + np.outer(steps * dt, o.velocity)   # (15)
        gamma = np.sum(((path - centres) / np.asarray(o.radii)) ** 2, axis=1) - 1.0
        k = int(np.argmin(gamma[1:])) + 1
        if gamma[k] <= MEET_GAMMA:
            met.append((j, k))
    return met


def _lateral(path: np.ndarray, k: int) -> np.ndarray:
    """A unit vector across the direction of travel at step k."""
    p = path.shape[1]
    d = path[min(k + 1, len(path) - 1)] - path[max(k - 1, 0)]
    d = d / np.linalg.norm(d) if np.linalg.norm(d) > 1e-12 else np.eye(p)[0]
    if p == 2:
        return np.array([-d[1], d[0]])
    for axis in (1, 2, 0):   # 3-D: the first axis not along the travel, made orthogonal to it
        n = np.eye(3)[axis] - d * d[axis]
        if np.linalg.norm(n) > 1e-6:
            return n / np.linalg.norm(n)
    raise AssertionError("unreachable")


def _bend(scenario: Scenario, path: np.ndarray, met: list[tuple[int, int]], sides: tuple[int, ...]) -> np.ndarray:
    """The path bent around each met obstacle to the given side (+1/-1), by a hat-shaped lateral
    offset centred at the step of closest approach."""
    K, dt = scenario.horizon, scenario.dt
    bent = path.copy()
    steps = np.arange(K + 1)
    step_length = max(float(np.median(np.linalg.norm(np.diff(path, axis=0), axis=1))), 1e-9)
    for (j, k), side in zip(met, sides):
        o = scenario.obstacles[j]
        n = _lateral(path, k)
        extent = 1.0 / math.sqrt(float(np.sum((n / np.asarray(o.radii)) ** 2)))   # centre to boundary along n
        centre = np.asarray(o.center) + np.asarray(o.velocity) * k * dt
        shift = float(n @ (centre - path[k])) + side * DETOUR_MARGIN * extent
        width = min(max(2.0, math.ceil(2 * DETOUR_MARGIN * extent / step_length)), K)
        hat = np.maximum(0.0, 1.0 - np.abs(steps - k) / width)
        hat[0] = 0.0   # x(0) is given
        bent += np.outer(hat, shift * n)
    return bent


def _start_from_path(scenario: Scenario, positions: np.ndarray) -> SolveResult:
    """A start (u, x) for the reference that follows `positions`: at every step the model turns
    the planar velocity that reaches the next path point into a control (its `desired`, the
    same map as the Sec. III-B guess), clipped to the box, and steps (2). Any model, so the
    states follow the dynamics."""
    model, vehicle = scenario.model, scenario.vehicle
    K, dt, p = scenario.horizon, scenario.dt, scenario.p
    prm = np.asarray(model.params(vehicle), dtype=float)
    x = np.zeros((K + 1, scenario.state_dim))
    u = np.zeros((K, scenario.control_dim))
    x[0] = scenario.initial_state
    lower, upper = scenario.u_lower, scenario.u_upper
    for k in range(K):
        want = (positions[k + 1] - x[k, :p]) / dt
        model.compiled.desired(x, u, k, want, dt, prm)
        u[k] = np.clip(u[k], lower[k], upper[k])
        model.compiled.step(x, u, k, dt, prm)
    return SolveResult(solver="homotopy_start", status="converged", u=u, x=x, cost=math.nan)


def homotopy_starts(scenario: Scenario, max_starts: int) -> list[tuple[str, SolveResult]]:
    """(label, start) per homotopy class of the obstacles the desired path meets (module
    docstring); the label names each met obstacle and its side, e.g. ``"obstacle 0 left, 2 right"``."""
    path = _desired_path(scenario)
    met = met_obstacles(scenario, path)
    if not met:
        return []
    if 2 ** len(met) <= max_starts:
        classes = list(itertools.product((1, -1), repeat=len(met)))
    else:   # a sample of the classes, the same for the same scenario
        from .store import fingerprint
        rng = np.random.default_rng(int(fingerprint(scenario)[:12], 16))
        picked = rng.choice(2 ** len(met), size=max_starts, replace=False)
        classes = [tuple(1 if (c >> i) & 1 else -1 for i in range(len(met))) for c in sorted(picked)]
    starts = []
    for sides in classes:
        start = _start_from_path(scenario, _bend(scenario, path, met, sides))
        label = ", ".join(f"{j} {'left' if s > 0 else 'right'}" for (j, _), s in zip(met, sides))
        starts.append((f"obstacle {label}", start))
    return starts


def _reference_verified(scenario: Scenario, result: SolveResult, config: Config) -> bool:
    """The reference's answer passes its status, KKT (kkt_ipopt) and second order checks."""
    tol = config.tolerances
    if result.status != "converged":
        return False
    kkt = checks.kkt_ipopt(scenario, result.solver, result.u, result.x, result.lam_dyn,
                           result.lam_u, result.status, tol)
    return kkt.passed and checks.second_order(scenario, result.solver, result.u, tol).passed


def search(scenario: Scenario, config: Config, solve, reference: SolveResult, reference_ok: bool,
           convex: SolveResult | None = None, second: SolveResult | None = None) -> dict:
    """The reference-side best-known optimum of `scenario` (module docstring).

    Parameters
    ----------
    solve : callable
        ``solve(name, scenario, warm_start=...) -> SolveResult`` that never raises; the homotopy
        starts are solved by the reference (``reference.solver``).
    reference : SolveResult
        The reference's ordinary solve (desired-motion start); `reference_ok` its verdict.
    convex : SolveResult or None
        Clarabel's optimum, for a convex scenario.
    second : SolveResult or None
        The second NLP reference's answer from the same start (a candidate when verified).

    Returns
    -------
    dict
        ``J_best`` (NaN when nothing was verified), ``source`` (which start gave it), ``starts``
        (solves tried, the desired-motion one included), ``verified`` (how many were verified),
        ``u_best`` (the controls, as nested lists) and ``seconds`` (the search's wall time, the
        reference's own solve excluded).
    """
    import time
    t0 = time.perf_counter()
    candidates = []
    if reference_ok:
        candidates.append((evaluate_cost(scenario, reference.u), "reference from the desired motion", reference.u))
    if second is not None and _reference_verified(scenario, second, config):
        candidates.append((evaluate_cost(scenario, second.u), f"{second.solver} from the desired motion", second.u))
    starts = homotopy_starts(scenario, config.gap_policy.max_starts)
    tried = 0
    for label, start in starts:
        if time.perf_counter() - t0 > config.gap_policy.search_time_s:
            break   # the budget is spent: the rest of the classes stay unexplored, and the rows say so
        tried += 1
        result = solve(reference.solver, scenario, warm_start=start)
        if _reference_verified(scenario, result, config):
            candidates.append((evaluate_cost(scenario, result.u), f"reference from {label}", result.u))
    if convex is not None and convex.status == "converged" and np.all(np.isfinite(convex.u)):
        candidates.append((evaluate_cost(scenario, convex.u), "convex certificate (Clarabel)", convex.u))
    finite = [c for c in candidates if math.isfinite(c[0])]
    seconds = time.perf_counter() - t0
    if not finite:
        return dict(J_best=math.nan, source="nothing verified", starts=1 + (second is not None) + tried,
                    verified=0, u_best=None,
                    seconds=seconds)
    J, source, u = min(finite, key=lambda c: c[0])
    return dict(J_best=float(J), source=source, starts=1 + (second is not None) + tried, verified=len(finite),
                u_best=np.asarray(u, dtype=float).tolist(), seconds=seconds)


def gap(J: float, J_best: float) -> float:
    """The optimality gap (J - J_best) / max(1, |J_best|) (SPEC §4.1); NaN when either is."""
    return (J - J_best) / max(1.0, abs(J_best)) if math.isfinite(J) and math.isfinite(J_best) else math.nan


def outcomes(entry: dict, audited: str, J_audited: float, audited_ok: bool,
             reference: str, J_reference: float, config: Config, reference_ok: bool = False) -> list[CheckOutcome]:
    """The ``best_known`` rows and each solver's ``optimality_gap`` rows.

    The audited answer, when verified (`audited_ok`), is a candidate too, and so is the
    reference's answer of this run when verified (`reference_ok`): an entry from a resumed
    sweep's cache can then never stand above what this run verified (an entry edited to NaN or to
    a higher cost made the audited answer its own best-known, audit 10). The audited solver's gap
    is judged against ``GapPolicy.tolerance`` (the gate applies the policy's share); the
    reference's gap is informational (the policy compares with it). Without a verified
    best-known optimum the gap cannot be judged: its rows are informational and say so.
    """
    J_best, source = entry["J_best"], entry["source"]
    if reference_ok and math.isfinite(J_reference) and not J_reference >= J_best:
        J_best, source = J_reference, f"the reference's answer of this run ({reference})"
    if audited_ok and math.isfinite(J_audited) and not J_audited >= J_best:
        J_best, source = J_audited, f"the audited solver ({audited})"
    best = CheckOutcome("best_known", "best_known")   # the same rows whether searched or cached
    best.add("J_best", J_best, INFORMATIONAL, detail=source)
    best.add("J_reference_best", entry["J_best"], INFORMATIONAL, detail=entry["source"])
    best.add("starts", entry["starts"], INFORMATIONAL, detail=f"{entry['verified']} verified candidates")
    policy = config.gap_policy
    judged = math.isfinite(J_best)
    why = "" if judged else "inconclusive: no verified best-known optimum"
    out = [best]
    for solver, J, is_audited in ((audited, J_audited, True), (reference, J_reference, False)):
        g = gap(J, J_best)
        o = CheckOutcome("optimality_gap", solver)
        if not judged:
            o.add("gap", g, INFORMATIONAL, detail=why)
        elif is_audited:
            o.add("gap", g, policy.tolerance, detail=f"J {J:.10g} against J_best {J_best:.10g}")
        else:
            o.add("gap", g, INFORMATIONAL, detail=f"reference: J {J:.10g} against J_best {J_best:.10g}")
        out.append(o)
    return out


class BestKnownCache:
    """Reference-side best-known entries kept with a sweep's store (``OUT/store/best_known.json``),
    keyed by the scenario's fingerprint, the reference, the tolerances and the code revision.
    Read only by a resumed sweep (`read`), which trusts the folder's earlier work as it trusts its
    finished chunks; a new sweep searches again and rewrites the file: a process a plugin left
    running can write the output folder, and an entry set to NaN between two sweeps made the
    worst local minimum pass (audit 10). The file is rewritten atomically."""

    def __init__(self, path: Path, context: str, read: bool = True):
        self.path, self.context = Path(path), context
        self.entries: dict[str, dict] = {}
        if not read:
            return
        try:   # bounded in size and depth (ocp.safe_read)
            data = read_json(self.path, limit=MAX_CACHE_BYTES, what="best-known cache")
            if isinstance(data, dict) and data.get("format") == FORMAT and isinstance(data.get("entries"), dict):
                self.entries = data["entries"]
        except ScenarioError:
            pass   # no cache yet, or an unreadable one: computed anew

    def key(self, scenario_fingerprint: str) -> str:
        return f"{scenario_fingerprint}|{self.context}"

    def get(self, scenario_fingerprint: str) -> dict | None:
        return self.entries.get(self.key(scenario_fingerprint))

    def put(self, scenario_fingerprint: str, entry: dict) -> None:
        self.entries[self.key(scenario_fingerprint)] = entry

    def save(self) -> None:
        from .store import write_atomic
        self.path.parent.mkdir(parents=True, exist_ok=True)
        write_atomic(self.path, json.dumps({"format": FORMAT, "entries": self.entries}).encode())


_MEMO = StructureCache(256)   # per process: the fault catalogue audits one scenario many times


def memoised(key: str, compute) -> tuple[dict, bool]:
    """The entry of `key`, computed on first use; (entry, whether it was remembered)."""
    if key in _MEMO:
        return _MEMO[key], True
    entry = compute()
    _MEMO[key] = entry
    return entry, False
