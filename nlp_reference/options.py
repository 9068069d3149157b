"""`IpoptOptions`: the settings of the IPOPT reference, validated at construction.

The options are baked into the CasADi `nlpsol` when it is built, so they are part of the
NLP cache key: solving with new options builds (once) a new solver for them.
"""
from __future__ import annotations

import math
import numbers
from dataclasses import dataclass, fields

LINEAR_SOLVERS = ("mumps", "ma27", "ma57", "ma77", "ma86", "ma97", "pardiso", "spral")
SCALING_METHODS = ("none", "gradient-based", "equilibration-based")


def _positive(name: str, value, *, allow_inf: bool = False) -> float:
    if isinstance(value, bool) or not isinstance(value, numbers.Real):
        raise ValueError(f"IpoptOptions.{name} must be a number, got {value!r}")
    v = float(value)
    if math.isnan(v) or v <= 0 or (math.isinf(v) and not allow_inf):
        bound = "> 0 (inf allowed)" if allow_inf else "finite and > 0"
        raise ValueError(f"IpoptOptions.{name} must be {bound}, got {value!r}")
    return v


def _integer(name: str, value, lo: int, hi: int | None = None) -> int:
    if isinstance(value, bool) or not isinstance(value, numbers.Integral):
        raise ValueError(f"IpoptOptions.{name} must be an integer, got {value!r}")
    if value < lo or (hi is not None and value > hi):
        where = f">= {lo}" if hi is None else f"in {lo}..{hi}"
        raise ValueError(f"IpoptOptions.{name} must be {where}, got {value!r}")
    return value


@dataclass(frozen=True)
class IpoptOptions:
    """Settings of `solve_ipopt`.

    Attributes
    ----------
    tol : float
        IPOPT ``tol``: the NLP error (IPOPT's optimality measure) for ``Solve_Succeeded``. Default
        1e-10, far tighter than IPOPT's 1e-8, as befits a reference.
    acceptable_tol : float
        IPOPT ``acceptable_tol`` (default 1e-6, IPOPT's own): the looser level behind
        ``Solved_To_Acceptable_Level``, reported as status ``inaccurate``.
    max_iter : int
        IPOPT ``max_iter`` (>= 0). Default 3000.
    max_wall_time : float
        IPOPT ``max_wall_time`` in seconds; ``inf`` (default) passes nothing.
    print_level : int
        IPOPT ``print_level`` 0..12. At 0 (default) CasADi's timing table and IPOPT's banner are
        silenced too.
    linear_solver : str
        IPOPT ``linear_solver``; only ``mumps`` (default) ships with CasADi's wheels.
    nlp_scaling_method : str
        IPOPT ``nlp_scaling_method``. Default ``none``, not IPOPT's ``gradient-based``: that one
        scales J by the gradient at the initial point, which is huge when the initial guess runs
        through an obstacle, and ``tol`` then holds only for the scaled problem (seen: a
        ``Solve_Succeeded`` point with a projected gradient of 6e-3). Unscaled, ``tol`` bounds the
        KKT residual of J itself, whatever the start.
    bound_relax_factor : float
        IPOPT ``bound_relax_factor`` (>= 0). Default 0, not IPOPT's 1e-8: with a relaxation the
        returned u may lie up to 1e-8·max(1, |bound|) outside the box, and clipping it would
        break the consistency of the returned x with u.
    warm_start_push : float
        For a warm start from a previous `SolveResult`: IPOPT's ``warm_start_bound_push``,
        ``warm_start_bound_frac``, ``warm_start_slack_bound_push``, ``warm_start_slack_bound_frac``
        and ``warm_start_mult_bound_push`` (> 0). Default 1e-9: keep the given point where it is.
    warm_start_mu_init : float
        For a warm start from a previous `SolveResult`: IPOPT's ``mu_init`` (> 0). Default 1e-8,
        a barrier parameter near the one of a converged solution.
    jit : bool
        Compile the NLP's functions to C with CasADi's JIT (needs a C compiler; slow to build,
        faster per solve on large problems). Default False.
    extra : tuple of (str, value) pairs
        Any other IPOPT option, e.g. ``(("mu_strategy", "monotone"),)``. An option IPOPT does
        not know is a `ValueError` when the solver is built; an option that is a field above
        must be set through that field.
    """

    tol: float = 1e-10
    acceptable_tol: float = 1e-6
    max_iter: int = 3000
    max_wall_time: float = math.inf
    print_level: int = 0
    linear_solver: str = "mumps"
    nlp_scaling_method: str = "none"
    bound_relax_factor: float = 0.0
    warm_start_push: float = 1e-9
    warm_start_mu_init: float = 1e-8
    jit: bool = False
    extra: tuple = ()

    def __post_init__(self):
        for name in ("tol", "acceptable_tol", "warm_start_push", "warm_start_mu_init"):
            object.__setattr__(self, name, _positive(name, getattr(self, name)))
        object.__setattr__(self, "max_wall_time", _positive("max_wall_time", self.max_wall_time, allow_inf=True))
        object.__setattr__(self, "max_iter", int(_integer("max_iter", self.max_iter, 0)))
        object.__setattr__(self, "print_level", int(_integer("print_level", self.print_level, 0, 12)))
        brf = self.bound_relax_factor
        if isinstance(brf, bool) or not isinstance(brf, numbers.Real) or not (0 <= brf < math.inf):
            raise ValueError(f"IpoptOptions.bound_relax_factor must be a finite number >= 0, got {brf!r}")
        object.__setattr__(self, "bound_relax_factor", float(brf))
        if self.linear_solver not in LINEAR_SOLVERS:
            raise ValueError(f"IpoptOptions.linear_solver must be one of {LINEAR_SOLVERS}, got {self.linear_solver!r}")
        if self.nlp_scaling_method not in SCALING_METHODS:
            raise ValueError(f"IpoptOptions.nlp_scaling_method must be one of {SCALING_METHODS}, got {self.nlp_scaling_method!r}")
        if not isinstance(self.jit, bool):
            raise ValueError(f"IpoptOptions.jit must be True or False, got {self.jit!r}")
        object.__setattr__(self, "extra", self._validated_extra(self.extra))

    @staticmethod
    def _validated_extra(extra) -> tuple:
        if isinstance(extra, dict):
            extra = tuple(extra.items())
        try:
            pairs = tuple(tuple(item) for item in extra)
        except TypeError:
            raise ValueError(f"IpoptOptions.extra must be a tuple of (name, value) pairs, got {extra!r}") from None
        own = {f.name for f in fields(IpoptOptions)} | {"print_time", "sb", "mu_init"}
        for item in pairs:
            if len(item) != 2 or not isinstance(item[0], str):
                raise ValueError(f"IpoptOptions.extra: each entry must be a (name, value) pair, got {item!r}")
            name, value = item
            if name in own or name.startswith("warm_start_"):
                raise ValueError(f"IpoptOptions.extra: {name!r} is set by IpoptOptions itself; use its field")
            if isinstance(value, bool) or not isinstance(value, (str, int, float)):
                raise ValueError(f"IpoptOptions.extra: the value of {name!r} must be a str, int or float, got {value!r}")
        return pairs

    def nlpsol_options(self, warm: bool) -> dict:
        """The CasADi ``nlpsol`` option dict; `warm` adds IPOPT's warm-start settings."""
        ipopt = {
            "tol": self.tol,
            "acceptable_tol": self.acceptable_tol,
            "max_iter": self.max_iter,
            "print_level": self.print_level,
            "linear_solver": self.linear_solver,
            "nlp_scaling_method": self.nlp_scaling_method,
            "bound_relax_factor": self.bound_relax_factor,
        }
        if math.isfinite(self.max_wall_time):
            ipopt["max_wall_time"] = self.max_wall_time
        if self.print_level == 0:
            ipopt["sb"] = "yes"  # no IPOPT banner
        if warm:
            ipopt["warm_start_init_point"] = "yes"
            ipopt["mu_init"] = self.warm_start_mu_init
            for name in ("bound_push", "bound_frac", "slack_bound_push", "slack_bound_frac", "mult_bound_push"):
                ipopt[f"warm_start_{name}"] = self.warm_start_push
        ipopt.update(dict(self.extra))
        opts = {"ipopt": ipopt, "print_time": self.print_level > 0,
                "calc_lam_p": False}  # d/dp multipliers are not used; skip their extra pass
        if self.jit:
            opts.update({"jit": True, "compiler": "shell",
                         "jit_options": {"flags": ["-O2"], "verbose": False}})
        return opts
