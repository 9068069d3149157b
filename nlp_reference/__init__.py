"""The reference solvers of SPEC §3: CasADi multiple shooting + IPOPT (and FATROP, on the same
NLP ordered by stage) for every scenario, and
cvxpy + Clarabel for the convex ones; plus the single-shooting J(u) with exact AD derivatives
that the verification uses as an independent gradient. Imports `ocp` only, never the paper
solver."""
from .fatrop import FatropOptions, solve_fatrop
from .ipopt import clear_cache, solve_ipopt
from .options import IpoptOptions
from .symbolic import SingleShooting, single_shooting

__all__ = ["solve_ipopt", "IpoptOptions", "solve_fatrop", "FatropOptions", "solve_convex", "single_shooting", "SingleShooting",
           "clear_cache"]


def __getattr__(name):
    # cvxpy takes ~1 s to import: loaded on first use of the convex reference, not by every
    # process that only needs IPOPT or the AD gradient
    if name == "solve_convex":
        from .convex import solve_convex
        return solve_convex
    raise AttributeError(f"module 'nlp_reference' has no attribute {name!r}")
