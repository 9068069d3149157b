"""The one status vocabulary of all solvers, and the result fields they share (SPEC §2, §7).

Each solver backend maps its native outcome onto these strings explicitly; an outcome it does
not know maps to `ERROR`. Non-convergence is a result with a status, never an exception.
"""
from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

CONVERGED = "converged"                    # stop test met to the requested tolerance
INACCURATE = "inaccurate"                  # solved to a looser, "acceptable" level only
MAX_ITER = "max_iter"                      # iteration limit reached; best iterate returned
TIME_LIMIT = "time_limit"                  # wall-time limit reached; best iterate returned
LINE_SEARCH_FAILED = "line_search_failed"  # no descent along the steepest direction
INFEASIBLE = "infeasible"                  # the backend declares the problem infeasible
NUMERICAL_ERROR = "numerical_error"        # NaN/Inf or a numerical breakdown in the backend
ERROR = "error"                            # any other failure, or an outcome we do not know

STATUSES = (CONVERGED, INACCURATE, MAX_ITER, TIME_LIMIT, LINE_SEARCH_FAILED, INFEASIBLE,
            NUMERICAL_ERROR, ERROR)
SUCCESS_STATUSES = (CONVERGED,)


@dataclass
class SolveResult:
    """What every solver returns (scipy-style names; setup time apart from solve time).

    Attributes
    ----------
    solver : str
    status : str
        One of `STATUSES`.
    success : bool
        ``status == "converged"``.
    u : ndarray, shape (K, m)
    x : ndarray, shape (K+1, n), ``x[0] = x(0)``
    cost : float
        J(u) by SPEC §1.2, as the solver computed it.
    nit : int
        Iterations.
    nfev, njev : int
        Cost and gradient evaluations.
    solve_time_s, setup_time_s : float
        Wall time of the solve, and of any one-off setup (compilation, NLP build) apart.
    message : str
    projected_gradient_inf : float
        ||gamma||_inf of (19) at the returned u, by the solver's own gradient (NaN if unknown).
    lam_dyn : ndarray, shape (K, n), or None
        Multipliers of the dynamics (2) as constraints x(k+1) - f(x(k), u(k)) = 0, row k, in the
        Lagrangian J + Σ_k lam_dyn(k)ᵀ (x(k+1) - f(x(k), u(k))) (IPOPT's sign of ``lam_g``).
        None from a solver without multipliers (the paper solver, a plugin).
    lam_u : ndarray, shape (K, m), or None
        Multipliers of the bounds u_min <= u(k) <= u_max: > 0 at an active upper bound, < 0 at
        an active lower one, 0 when free (IPOPT's sign of ``lam_x``). None without multipliers.
    extra : dict
        Backend-specific fields.
    """

    solver: str
    status: str
    u: np.ndarray
    x: np.ndarray
    cost: float
    nit: int = 0
    nfev: int = 0
    njev: int = 0
    solve_time_s: float = 0.0
    setup_time_s: float = 0.0
    message: str = ""
    projected_gradient_inf: float = float("nan")
    lam_dyn: np.ndarray | None = None
    lam_u: np.ndarray | None = None
    extra: dict = field(default_factory=dict)

    def __post_init__(self):
        if self.status not in STATUSES:
            raise ValueError(f"status {self.status!r} is not in the project's vocabulary {STATUSES}")

    @property
    def success(self) -> bool:
        return self.status in SUCCESS_STATUSES

    @property
    def fun(self) -> float:
        """scipy's name for the cost."""
        return self.cost

    def to_json_dict(self) -> dict:
        """The JSON object of SPEC §5 (fixed keys first, then more)."""
        def num(v):
            v = float(v)
            return v if np.isfinite(v) else None
        return {
            "solver": self.solver, "status": self.status, "success": self.success,
            "cost": num(self.cost), "u": np.asarray(self.u).tolist(), "x": np.asarray(self.x).tolist(),
            "iterations": int(self.nit), "solve_time_s": float(self.solve_time_s),
            "projected_gradient_inf": num(self.projected_gradient_inf),
            "function_evaluations": int(self.nfev), "gradient_evaluations": int(self.njev),
            "setup_time_s": float(self.setup_time_s), "message": self.message,
            "lam_dyn": None if self.lam_dyn is None else np.asarray(self.lam_dyn).tolist(),
            "lam_u": None if self.lam_u is None else np.asarray(self.lam_u).tolist(),
        }


def finite_controls(u, scenario) -> bool:
    """Whether `u` is controls a check can judge: a finite array of shape (K, m) of `scenario`."""
    if u is None:
        return False
    try:
        u = np.asarray(u, dtype=float)
    except (TypeError, ValueError):
        return False
    return u.shape == (scenario.horizon, scenario.control_dim) and bool(np.all(np.isfinite(u)))


def failed_result(solver: str, scenario, message: str, status: str = ERROR, **fields) -> SolveResult:
    """A result without an answer: u, shape (K, m), x, shape (K+1, n), and the cost NaN;
    `fields` are further `SolveResult` fields (times, iterations, extra)."""
    K, m, n = scenario.horizon, scenario.control_dim, scenario.state_dim
    return SolveResult(solver=solver, status=status, u=np.full((K, m), np.nan), x=np.full((K + 1, n), np.nan),
                       cost=float("nan"), message=message, **fields)
