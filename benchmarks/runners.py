"""The solvers as benchmark runners on one scenario, all from the same initial guess.

Three are the project's own or always installed (below); the optional peers of issue 15
(FATROP, OpEn, acados) live in `benchmarks.peers` and are looked up there by name.

- ``paper``: `paper_solver.solve` with its defaults (compiled path; Step 1 computes the initial
  guess inside the timed call). Timed: the whole Python call.
- ``ipopt``: `nlp_reference.solve_ipopt` through the prebuilt parametric NLP (built by the
  constructor, its build time is ``setup_s``), started at the paper solver's initial guess.
  Timed: IPOPT's own ``solve_time_s``, the `nlpsol` call only (parameter assembly and result
  checks of the wrapper excluded; the whole call is kept as ``wall_s``).
- ``lbfgsb``: `scipy.optimize.minimize(method="L-BFGS-B")` on the paper solver's compiled
  single-shooting cost and gradient (`paper_solver.objective`, one compiled call per
  evaluation), the box as bounds. Timed: the whole `minimize` call.
"""
from __future__ import annotations

import time
from dataclasses import dataclass

import numpy as np
from scipy.optimize import Bounds, minimize

from nlp_reference import IpoptOptions, solve_ipopt
from ocp import Scenario
from paper_solver import PaperSolverOptions, compile_kernels, initial_controls, objective, solve

PAPER_OPTIONS = PaperSolverOptions()   # eps = 1e-10 on <gamma, gamma> (20): ||gamma||_2 < 1e-5
IPOPT_OPTIONS = IpoptOptions()         # the reference's tol = 1e-10 (see benchmarks/README.md)
# pgtol (gtol) = 1e-5 on scipy's projected-gradient inf-norm; ftol so small that it never ends
# the run first; limits far above what any run needs.
LBFGSB_OPTIONS = {"gtol": 1e-5, "ftol": 1e-15, "maxiter": 20000, "maxfun": 40000}
_LBFGSB_STATUS = {0: "converged", 1: "max_iter", 2: "line_search_failed"}


@dataclass
class Run:
    """One timed solve."""

    solver: str
    time_s: float    # the timed quantity (see the module docstring)
    wall_s: float    # the whole Python call
    status: str
    cost: float      # as the solver reports it
    nit: int
    nfev: int
    njev: int
    u: np.ndarray    # (K, m)


class PaperRunner:
    """The paper solver, from its own initial guess (the desired motion, Step 1)."""

    solver = "paper"

    def __init__(self, scenario: Scenario, u0: np.ndarray):
        t0 = time.perf_counter()
        compile_kernels()
        self.setup_s = time.perf_counter() - t0
        self.scenario = scenario
        if not np.array_equal(initial_controls(scenario), u0):
            raise ValueError("the paper solver's initial guess differs from the shared u0")

    def __call__(self) -> Run:
        t0 = time.perf_counter()
        r = solve(self.scenario, options=PAPER_OPTIONS)
        t = time.perf_counter() - t0
        return Run(self.solver, t, t, r.status, r.cost, r.nit, r.nfev, r.njev, r.u)


class IpoptRunner:
    """IPOPT on the prebuilt NLP of the scenario's structure, started at u0."""

    solver = "ipopt"

    def __init__(self, scenario: Scenario, u0: np.ndarray, options: IpoptOptions = IPOPT_OPTIONS):
        self.scenario, self.u0, self.options = scenario, u0, options
        self.setup_s = solve_ipopt(scenario, options=options, warm_start=u0).setup_time_s  # builds once

    def __call__(self) -> Run:
        t0 = time.perf_counter()
        r = solve_ipopt(self.scenario, options=self.options, warm_start=self.u0)
        wall = time.perf_counter() - t0
        return Run(self.solver, r.solve_time_s, wall, r.status, r.cost, r.nit, r.nfev, r.njev, r.u)


class LbfgsbRunner:
    """scipy's L-BFGS-B on the compiled single-shooting cost and gradient, started at u0."""

    solver = "lbfgsb"

    def __init__(self, scenario: Scenario, u0: np.ndarray):
        t0 = time.perf_counter()
        self.fun = objective(scenario)
        self.u0 = np.ascontiguousarray(u0, dtype=float).reshape(-1)
        self.fun(self.u0)
        self.bounds = Bounds(scenario.u_lower.reshape(-1), scenario.u_upper.reshape(-1))
        self.shape = u0.shape
        self.setup_s = time.perf_counter() - t0

    def __call__(self) -> Run:
        t0 = time.perf_counter()
        r = minimize(self.fun, self.u0, jac=True, method="L-BFGS-B", bounds=self.bounds,
                     options=LBFGSB_OPTIONS)
        t = time.perf_counter() - t0
        status = _LBFGSB_STATUS.get(int(r.status), "error")
        return Run(self.solver, t, t, status, float(r.fun), int(r.nit), int(r.nfev), int(r.njev),
                   np.asarray(r.x).reshape(self.shape))


RUNNERS = {"paper": PaperRunner, "ipopt": IpoptRunner, "lbfgsb": LbfgsbRunner}


def runner_class(name: str):
    """The runner class of `name`: one of RUNNERS or a peer of `benchmarks.peers`."""
    if name in RUNNERS:
        return RUNNERS[name]
    from . import peers
    return peers.runner_class(name)


def runners_for(scenario: Scenario, solvers=("paper", "ipopt", "lbfgsb"), absent: dict | None = None) -> dict:
    """The runners of `solvers` on `scenario`, all from the paper solver's initial guess.

    A peer that cannot run on this scenario (`benchmarks.peers.PeerUnavailable`, e.g. its
    build failed) is left out and, when `absent` is given, ``absent[name]`` says why.
    """
    from .peers import PeerUnavailable
    u0 = initial_controls(scenario)
    out = {}
    for name in solvers:
        try:
            out[name] = runner_class(name)(scenario, u0)
        except PeerUnavailable as exc:
            if absent is None:
                raise
            absent[name] = str(exc)
    return out
