"""FATROP (through CasADi) on the project's multiple-shooting NLP, ordered stage by stage.

FATROP exploits the optimal-control structure (a Riccati recursion) and finds it itself with
``structure_detection = "auto"``, which needs the decision variables and the constraints in
stage order:

    w = [x(0), u(0), x(1), u(1), …, x(K-1), u(K-1), x(K)]
    g = [x(1) - f(x(0), u(0)),  x(0) - x0,            (stage 0: dynamics first, then x(0) fixed)
         x(2) - f(x(1), u(1)), …, x(K) - f(x(K-1), u(K-1))]

every constraint an equality (the ``equality`` flags), the control box as bounds on w. The
dynamics f and the cost J are `nlp_reference.symbolic.step` and `cost_expression`, the same
pieces as the IPOPT reference, with every number of the scenario a parameter
(`nlp_reference.parameters`): one solver per problem structure, built once and cached.

Timed: the ``nlpsol`` call only (as IPOPT in benchmarks.runners); its build is ``setup_s``.
"""
from __future__ import annotations

import time
from dataclasses import dataclass

import casadi as ca
import numpy as np

from nlp_reference.parameters import parameter_layout, parameter_values, state_dim
from nlp_reference.symbolic import cost_expression, single_shooting, step
from ocp import Scenario
from ocp import results as R

from ..runners import Run

# tol as IPOPT's in the reference (benchmarks/README.md): FATROP is an interior-point method
# inspired by IPOPT, and at looser tolerances it stops with controls inside active bounds.
FATROP_OPTIONS = {"tol": 1e-10, "print_level": 0, "max_iter": 3000}


def availability() -> tuple[bool, str]:
    """(True, "casadi X fatrop") when CasADi has the FATROP plugin, else (False, why)."""
    try:
        if ca.has_nlpsol("fatrop"):
            return True, f"casadi {ca.__version__} (nlpsol plugin fatrop)"
    except Exception as exc:  # a broken plugin loader: say what it said
        return False, f"casadi {ca.__version__}: loading the fatrop plugin failed: {exc}"
    return False, f"casadi {ca.__version__} has no fatrop nlpsol plugin"


@dataclass(frozen=True)
class StagewiseNlp:
    """The stage-ordered NLP of one structure and its FATROP solver."""

    structure: tuple
    solver: ca.Function
    n: int
    m: int
    build_time_s: float

    def unpack(self, w) -> tuple[np.ndarray, np.ndarray]:
        """(x, u) from w: x shape (K+1, n) with x[0] = x(0), u shape (K, m)."""
        K, n, m = self.structure[2], self.n, self.m
        w = np.asarray(w, dtype=float).reshape(-1)
        stages = w[:K * (n + m)].reshape(K, n + m)
        x = np.vstack([stages[:, :n], w[K * (n + m):][None, :]])
        return x, stages[:, n:].copy()

    def pack(self, x: np.ndarray, u: np.ndarray) -> np.ndarray:
        """w from x (K+1, n) and u (K, m), stage order."""
        return np.concatenate([np.hstack([x[:-1], u]).reshape(-1), x[-1]])


_CACHE: dict[tuple, StagewiseNlp] = {}


def stagewise_expressions(structure: tuple):
    """(w, p, J, g, equality flags) of the stage-ordered NLP of `structure`, CasADi SX."""
    model, _mission, K, p, _shapes = structure
    n, m = state_dim(model, p), p
    layout = parameter_layout(structure)
    P = ca.SX.sym("par", layout.size)
    par = layout.unpack(P)
    X = [ca.SX.sym(f"x{k}", n) for k in range(K + 1)]
    U = [ca.SX.sym(f"u{k}", m) for k in range(K)]
    w, g = [], []
    for k in range(K):
        w += [X[k], U[k]]
        g.append(X[k + 1] - step(model, X[k], U[k], par["dt"], p))   # (2), the gap-closing constraint
        if k == 0:
            g.append(X[0] - par["x0"])                                # x(0) fixed: a path equality of stage 0
    w.append(X[K])
    J = cost_expression(structure, X, U, par)
    g = ca.vertcat(*g)
    return ca.vertcat(*w), P, J, g, [True] * g.shape[0]


def stagewise_nlp(structure: tuple) -> StagewiseNlp:
    """The cached FATROP solver of `structure` (built on first use)."""
    if structure in _CACHE:
        return _CACHE[structure]
    t0 = time.perf_counter()
    w, P, J, g, equality = stagewise_expressions(structure)
    opts = {"structure_detection": "auto", "equality": equality, "expand": True, "print_time": False,
            "fatrop": dict(FATROP_OPTIONS)}
    solver = ca.nlpsol("ocp_fatrop", "fatrop", {"x": w, "p": P, "f": J, "g": g}, opts)
    model, _mission, _K, p, _shapes = structure
    nlp = StagewiseNlp(structure, solver, state_dim(model, p), p, time.perf_counter() - t0)
    _CACHE[structure] = nlp
    return nlp


def map_status(stats: dict) -> str:
    """The project's status for FATROP's stats: ``converged`` on success, ``max_iter`` at the
    iteration limit, otherwise ``error``."""
    if stats.get("success"):
        return R.CONVERGED
    if int(stats.get("iter_count", 0)) >= FATROP_OPTIONS["max_iter"]:
        return R.MAX_ITER
    return R.ERROR


class Runner:
    """FATROP on the stage-ordered NLP, started at u0 and the states simulated from it."""

    solver = "fatrop"

    def __init__(self, scenario: Scenario, u0: np.ndarray):
        t0 = time.perf_counter()
        self.nlp = stagewise_nlp(scenario.structure)
        K, m = scenario.horizon, scenario.control_dim
        x0 = single_shooting(scenario).states(u0)
        inf_x = np.full((K + 1, self.nlp.n), np.inf)
        self.args = {
            "x0": self.nlp.pack(x0, u0), "p": parameter_values(scenario), "lbg": 0.0, "ubg": 0.0,
            "lbx": self.nlp.pack(-inf_x, np.broadcast_to(scenario.u_lower, (K, m))),
            "ubx": self.nlp.pack(inf_x, np.broadcast_to(scenario.u_upper, (K, m))),
        }
        self.setup_s = time.perf_counter() - t0

    def __call__(self) -> Run:
        t0 = time.perf_counter()
        sol = self.nlp.solver(**self.args)
        t = time.perf_counter() - t0
        stats = self.nlp.solver.stats()
        _x, u = self.nlp.unpack(sol["x"])
        return Run(self.solver, t, t, map_status(stats), float(sol["f"]), int(stats.get("iter_count", -1)),
                   int(stats.get("n_call_nlp_f", -1)), int(stats.get("n_call_nlp_grad_f", -1)), u)
