"""FATROP (through CasADi) as a benchmark peer: the project's second reference,
`nlp_reference.fatrop`, on the stage-ordered multiple-shooting NLP of
`nlp_reference.formulation` (one formulation for the reference, the KKT check and this peer)::

    w = [x(0), u(0), x(1), u(1), …, x(K-1), u(K-1), x(K)]
    g = [x(0) - x0, x(1) - f(x(0), u(0)), …, x(K) - f(x(K-1), u(K-1))]

every constraint an equality, ``structure_detection = "auto"``, the control box as bounds on w,
one solver per problem structure, built once and cached.

Timed: the ``nlpsol`` call only (as IPOPT in benchmarks.runners); its build is ``setup_s``.
"""
from __future__ import annotations

import time

import casadi as ca
import numpy as np

from nlp_reference.fatrop import FatropOptions, _solver
from nlp_reference.formulation import StagewiseNlp, stagewise
from nlp_reference.parameters import parameter_values
from nlp_reference.symbolic import single_shooting
from ocp import Scenario
from ocp import results as R

from ..runners import Run

# tol as IPOPT's in the reference (benchmarks/README.md): FATROP is an interior-point method
# inspired by IPOPT, and at looser tolerances it stops with controls inside active bounds.
FATROP_OPTIONS = FatropOptions()

__all__ = ["availability", "stagewise_expressions", "StagewiseNlp", "Runner", "map_status"]


def availability() -> tuple[bool, str]:
    """(True, "casadi X fatrop") when CasADi has the FATROP plugin, else (False, why)."""
    try:
        if ca.has_nlpsol("fatrop"):
            return True, f"casadi {ca.__version__} (nlpsol plugin fatrop)"
    except Exception as exc:  # a broken plugin loader: say what it said
        return False, f"casadi {ca.__version__}: loading the fatrop plugin failed: {exc}"
    return False, f"casadi {ca.__version__} has no fatrop nlpsol plugin"


def stagewise_expressions(structure: tuple):
    """(w, p, J, g, equality flags) of the stage-ordered NLP of `structure`, CasADi SX."""
    nlp = stagewise(structure).nlp
    return nlp["x"], nlp["p"], nlp["f"], nlp["g"], [True] * int(nlp["g"].shape[0])


def map_status(stats: dict) -> str:
    """The project's status for FATROP's stats: ``converged`` on success, ``max_iter`` at the
    iteration limit, otherwise ``error``."""
    if stats.get("success"):
        return R.CONVERGED
    if int(stats.get("iter_count", 0)) >= FATROP_OPTIONS.max_iter:
        return R.MAX_ITER
    return R.ERROR


class Runner:
    """FATROP on the stage-ordered NLP, started at u0 and the states simulated from it."""

    solver = "fatrop"

    def __init__(self, scenario: Scenario, u0: np.ndarray):
        t0 = time.perf_counter()
        self.nlp = stagewise(scenario.structure)
        self.fatrop, _ = _solver(scenario.structure, FATROP_OPTIONS)
        x0 = single_shooting(scenario).states(u0)
        lbx, ubx = self.nlp.bounds(scenario)
        self.args = {"x0": self.nlp.pack(u0, x0), "p": parameter_values(scenario), "lbg": 0.0, "ubg": 0.0,
                     "lbx": lbx, "ubx": ubx}
        self.setup_s = time.perf_counter() - t0

    def __call__(self) -> Run:
        t0 = time.perf_counter()
        sol = self.fatrop(**self.args)
        t = time.perf_counter() - t0
        stats = self.fatrop.stats()
        u, _x = self.nlp.unpack(sol["x"])
        return Run(self.solver, t, t, map_status(stats), float(sol["f"]), int(stats.get("iter_count", -1)),
                   int(stats.get("n_call_nlp_f", -1)), int(stats.get("n_call_nlp_grad_f", -1)), u)
